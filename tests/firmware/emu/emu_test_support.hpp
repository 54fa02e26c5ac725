// What the emulator's tests share: the paths of the programs, images and
// mazes, and a robot on the project's images.
#ifndef RONNY_TESTS_EMU_EMU_TEST_SUPPORT_HPP
#define RONNY_TESTS_EMU_EMU_TEST_SUPPORT_HPP

#include <array>
#include <memory>
#include <string>
#include <vector>

#include "emu/emulated_robot.hpp"
#include "emu/pin_signals.hpp"

namespace ronny::emu::test {

std::string projectImage(Unit unit);      // the build's ronny_<unit>.elf
std::string testImage(const std::string &name); // tests/firmware/emu/images, built for the tests
EmulatorImages projectImages();
std::string bundledMaze(const std::string &name); // resources/mazes/<name>
sim::Maze loadTestMaze(const std::string &name);
std::string workPath(const std::string &name);

// A recorded pin, measured over [from, to): the rate of its rising edges,
// the share of time it was high, and each high pulse's width.
struct Waveform {
    double frequencyHz = 0.0;
    double duty = 0.0;
    std::vector<SimTime> highWidths;
    int risingEdges = 0;
};
Waveform measure(const PinRecorder &recorder, SimTime from, SimTime to);

// One of the tests' own images on all three units, PB0 of each recorded.
struct SameImageRobot {
    SameImageRobot(const std::string &image, const EmulatorOptions &options);
    EmulatedRobot robot;
    std::array<std::unique_ptr<PinRecorder>, kUnitCount> pb0;
};

// The median of some values (0 for none).
double median(std::vector<double> values);

} // namespace ronny::emu::test

#endif
