// What the emulator's tests share: the paths of the programs, images and
// mazes, and a robot on the project's images.
#ifndef RONNY_TESTS_EMU_EMU_TEST_SUPPORT_HPP
#define RONNY_TESTS_EMU_EMU_TEST_SUPPORT_HPP

#include <memory>
#include <string>

#include "emulated_robot.hpp"

namespace ronny::emu::test {

std::string projectImage(Unit unit);      // the build's ronny_<unit>.elf
std::string testImage(const std::string &name); // tests/emu/images, built for the tests
EmulatorImages projectImages();
std::string bundledMaze(const std::string &name); // resources/mazes/<name>
sim::Maze loadTestMaze(const std::string &name);
std::string workPath(const std::string &name);

} // namespace ronny::emu::test

#endif
