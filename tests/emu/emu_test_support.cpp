#include "emu_test_support.hpp"

#include <stdexcept>
#include <vector>

#include "maze_load.hpp"

namespace ronny::emu::test {

std::string projectImage(Unit unit) { return std::string(RONNY_EMU_IMAGE_DIR) + "/ronny_" + unitName(unit) + ".elf"; }

std::string testImage(const std::string &name) { return std::string(RONNY_EMU_TEST_IMAGE_DIR) + "/" + name; }

EmulatorImages projectImages()
{
    return {projectImage(Unit::Control), projectImage(Unit::Sensor), projectImage(Unit::Comm)};
}

std::string bundledMaze(const std::string &name) { return std::string(RONNY_EMU_MAZE_DIR) + "/" + name; }

sim::Maze loadTestMaze(const std::string &name)
{
    std::vector<std::string> problems;
    auto maze = sim::loadValidMaze(bundledMaze(name), problems);
    if (!maze)
        throw std::runtime_error("cannot load " + name);
    return *maze;
}

std::string workPath(const std::string &name) { return std::string(RONNY_EMU_WORK_DIR) + "/" + name; }

} // namespace ronny::emu::test
