#include "tests/firmware/emu/emu_test_support.hpp"

#include <algorithm>
#include <optional>
#include <stdexcept>
#include <vector>

#include "sim/maze_load.hpp"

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

Waveform measure(const PinRecorder &recorder, SimTime from, SimTime to)
{
    Waveform wave;
    const auto &changes = recorder.changes();
    // The level at `from`: the last change before it (or the opposite of the first after).
    bool level = false;
    size_t i = 0;
    while (i < changes.size() && changes[i].at < from)
        level = changes[i++].level;
    if (i == 0 && !changes.empty())
        level = !changes[0].level;
    SimTime high = 0, last = from;
    std::vector<SimTime> rises;
    std::optional<SimTime> rose;
    for (; i < changes.size() && changes[i].at < to; ++i) {
        const auto &change = changes[i];
        if (level)
            high += change.at - last;
        last = change.at;
        if (change.level && !level) {
            rises.push_back(change.at);
            rose = change.at;
        } else if (!change.level && level && rose) {
            wave.highWidths.push_back(change.at - *rose);
        }
        level = change.level;
    }
    if (level)
        high += to - last;
    wave.duty = static_cast<double>(high) / static_cast<double>(to - from);
    wave.risingEdges = static_cast<int>(rises.size());
    if (rises.size() >= 2)
        wave.frequencyHz = (rises.size() - 1) / sim::seconds(rises.back() - rises.front());
    return wave;
}

SameImageRobot::SameImageRobot(const std::string &image, const EmulatorOptions &options)
    : robot(loadTestMaze("01-straight.txt"), EmulatorImages{testImage(image), testImage(image), testImage(image)},
            options)
{
    for (Unit unit : kUnits)
        pb0[static_cast<size_t>(unit)] =
            std::make_unique<PinRecorder>(robot.chip(unit), robot.peripherals(unit).gpio, pins::pb(0));
}

double median(std::vector<double> values)
{
    if (values.empty())
        return 0.0;
    std::sort(values.begin(), values.end());
    return values[values.size() / 2];
}

} // namespace ronny::emu::test
