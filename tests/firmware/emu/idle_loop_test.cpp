// Chips that wait by polling RAM in their main loop, as the robot's images
// do: the robot does not run such an idle loop until an interrupt reaches
// it, and everything comes out as running every instruction: each pin
// edge at the same moment, and every chip's registers and RAM the same at
// the end. A loop that polls an I/O register is no idle loop.
#include <gtest/gtest.h>

#include "tests/firmware/emu/emu_test_support.hpp"

namespace ronny::emu::test {
namespace {

struct PollRun {
    std::array<std::vector<PinRecorder::Change>, kUnitCount> toggles;
    std::array<std::vector<uint8_t>, kUnitCount> data; // registers, I/O and RAM at the end
    std::array<uint64_t, kUnitCount> cycles{}, idleLoops{};
};

// The image on all three units for 300 ms.
PollRun runPollingChips(const std::string &image, bool skipIdleLoops)
{
    EmulatorOptions options;
    options.skipIdleLoops = skipIdleLoops;
    SameImageRobot chips(image, options);
    chips.robot.runUntil(300 * sim::kMillisecond);
    EXPECT_FALSE(chips.robot.crash().has_value()) << chips.robot.crash()->describe();
    PollRun run;
    for (Unit unit : kUnits) {
        const size_t i = static_cast<size_t>(unit);
        const Chip &chip = chips.robot.chip(unit);
        run.toggles[i] = chips.pb0[i]->changes();
        for (unsigned address = 0; address <= mega::kRamEnd; ++address)
            run.data[i].push_back(chip.reg(static_cast<mega::Address>(address)));
        run.cycles[i] = chip.cycle();
        run.idleLoops[i] = chip.idleLoopsFound();
    }
    return run;
}

void expectTheSame(const PollRun &skipped, const PollRun &everyInstruction)
{
    for (Unit unit : kUnits) {
        const size_t i = static_cast<size_t>(unit);
        ASSERT_EQ(skipped.toggles[i].size(), everyInstruction.toggles[i].size()) << unitName(unit);
        for (size_t k = 0; k < skipped.toggles[i].size(); ++k)
            EXPECT_EQ(skipped.toggles[i][k].at, everyInstruction.toggles[i][k].at) << unitName(unit) << " edge " << k;
        EXPECT_EQ(skipped.cycles[i], everyInstruction.cycles[i]) << unitName(unit);
        EXPECT_TRUE(skipped.data[i] == everyInstruction.data[i]) << unitName(unit) << ": registers or RAM differ";
        EXPECT_EQ(everyInstruction.idleLoops[i], 0u) << "switched off";
        // Toggled every millisecond of the chip's own clock (20,000 cycles).
        EXPECT_GE(skipped.toggles[i].size(), 270u) << unitName(unit);
    }
}

TEST(IdleLoops, APollingLoopIsNotRunAndEverythingComesOutTheSame)
{
    const PollRun skipped = runPollingChips("idle_poll_atmega1284p.elf", true);
    const PollRun everyInstruction = runPollingChips("idle_poll_atmega1284p.elf", false);
    expectTheSame(skipped, everyInstruction);
    for (Unit unit : kUnits) // found again after each interrupt
        EXPECT_GE(skipped.idleLoops[static_cast<size_t>(unit)], 250u) << unitName(unit);
}

TEST(IdleLoops, ALoopThatPollsAPeripheralIsRunInFull)
{
    const PollRun skipped = runPollingChips("idle_poll_timer_atmega1284p.elf", true);
    const PollRun everyInstruction = runPollingChips("idle_poll_timer_atmega1284p.elf", false);
    expectTheSame(skipped, everyInstruction);
    for (Unit unit : kUnits)
        EXPECT_EQ(skipped.idleLoops[static_cast<size_t>(unit)], 0u) << unitName(unit);
}

} // namespace
} // namespace ronny::emu::test
