// Chips that sleep waiting for an interrupt: while all three sleep and the
// bus is idle, the robot skips the slices in which nothing can happen, up
// to the next event, and every chip still wakes at its exact cycle.
#include <gtest/gtest.h>

#include "tests/firmware/emu/emu_test_support.hpp"

namespace ronny::emu::test {
namespace {

struct SleepRun {
    std::array<std::vector<PinRecorder::Change>, kUnitCount> toggles;
    uint64_t steps = 0;
};

// The sleeping image (Timer1 wakes it every millisecond of its clock to
// toggle PB0) on all three units, for half a second.
SleepRun runSleepingChips(bool skipSleep)
{
    EmulatorOptions options;
    options.skipSleep = skipSleep;
    SameImageRobot chips("sleep_timer_atmega1284p.elf", options);
    chips.robot.runUntil(500 * sim::kMillisecond);
    EXPECT_FALSE(chips.robot.crash().has_value()) << chips.robot.crash()->describe();
    SleepRun run;
    for (Unit unit : kUnits)
        run.toggles[static_cast<size_t>(unit)] = chips.pb0[static_cast<size_t>(unit)]->changes();
    run.steps = chips.robot.steps();
    return run;
}

TEST(Sleep, SleepingChipsSkipTheSlicesAndWakeOnTheirCycle)
{
    const SleepRun skipped = runSleepingChips(true);
    const SleepRun oneByOne = runSleepingChips(false);
    for (Unit unit : kUnits) {
        const auto &toggles = skipped.toggles[static_cast<size_t>(unit)];
        const auto &reference = oneByOne.toggles[static_cast<size_t>(unit)];
        ASSERT_EQ(toggles.size(), reference.size()) << unitName(unit);
        for (size_t i = 0; i < toggles.size(); ++i) {
            EXPECT_EQ(toggles[i].at, reference[i].at) << unitName(unit) << " toggle " << i;
            EXPECT_EQ(toggles[i].level, reference[i].level) << unitName(unit) << " toggle " << i;
        }
        // One toggle per 20,000 cycles of the chip's own clock (OCR1A 2499 at clk/8).
        ASSERT_GE(toggles.size(), 400u) << unitName(unit);
        const SimTime period = static_cast<SimTime>(20000.0 * 1e9 / board::clockOf(unit));
        for (size_t i = 1; i < toggles.size(); ++i)
            EXPECT_NEAR(toggles[i].at - toggles[i - 1].at, period, 1) << unitName(unit) << " toggle " << i;
    }
    // Half a second is 125,000 slices of 4 us; the sleeping chips need the
    // 2,000 world steps and a few slices around each wake.
    std::printf("slices run: %llu skipping, %llu one by one\n", static_cast<unsigned long long>(skipped.steps),
                static_cast<unsigned long long>(oneByOne.steps));
    EXPECT_GE(oneByOne.steps, 125000u);
    EXPECT_LT(skipped.steps, oneByOne.steps / 10);
}

} // namespace
} // namespace ronny::emu::test
