// The emulated EEPROM's write enable window, on a tiny image of the tests'
// own (images/eeprom_window.c): EEPE starts a write only within four clock
// cycles of EEMPE, as the datasheet's safety sequence says; later, or
// without EEMPE, it is ignored. A write takes the programming time (erase
// and write: 3.4 ms) before the byte holds its value and EEPE clears.
#include <gtest/gtest.h>

#include "tests/firmware/emu/emu_test_support.hpp"

namespace ronny::emu::test {
namespace {

TEST(EepromWindow, EepeWritesOnlyWithinFourCyclesOfEempe)
{
    SameImageRobot chips("eeprom_window_atmega1284p.elf", EmulatorOptions{});
    chips.robot.runUntil(1 * sim::kMillisecond);
    // The first write runs: EEPE set, the byte not yet programmed.
    const Eeprom &eeprom = chips.robot.peripherals(Unit::Control).eeprom;
    EXPECT_TRUE(eeprom.busy());
    EXPECT_EQ(eeprom.contents().bytes()[0], 0xFF);
    chips.robot.runUntil(20 * sim::kMillisecond);
    ASSERT_FALSE(chips.robot.crash().has_value()) << chips.robot.crash()->describe();

    EXPECT_EQ(eeprom.contents().bytes()[0], 0x11) << "EEPE at the instruction after EEMPE";
    EXPECT_EQ(eeprom.contents().bytes()[1], 0xFF) << "EEPE eight cycles after EEMPE";
    EXPECT_EQ(eeprom.contents().bytes()[2], 0xFF) << "EEPE without EEMPE";
    EXPECT_EQ(eeprom.writes(), 1u);
    EXPECT_FALSE(eeprom.busy());

    // PB0: high while the write ran, then high for good after the ignored
    // attempts (which took no programming time).
    const auto &changes = chips.pb0[static_cast<size_t>(Unit::Control)]->changes();
    ASSERT_EQ(changes.size(), 3u);
    const double writeMs = sim::seconds(changes[1].at - changes[0].at) * 1000.0;
    EXPECT_NEAR(writeMs, 3.4, 0.05);
    EXPECT_LT(sim::seconds(changes[2].at - changes[1].at) * 1000.0, 0.1);
    EXPECT_TRUE(changes[2].level);
}

} // namespace
} // namespace ronny::emu::test
