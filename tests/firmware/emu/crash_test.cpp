// A chip that crashes stops the robot and is reported with its unit, its
// program counter and the emulated time: a jump past the end of the
// program, a call through a null pointer, SLEEP with interrupts disabled,
// and a stack that runs into .bss.
#include <gtest/gtest.h>

#include "tests/firmware/emu/emu_test_support.hpp"
#include "tests/support/process_runner.hpp"

namespace ronny::emu::test {
namespace {

Crash crashOf(Unit unit, const std::string &image)
{
    EmulatorImages images = projectImages();
    (unit == Unit::Control ? images.control : unit == Unit::Sensor ? images.sensor : images.comm) = testImage(image);
    EmulatedRobot robot(loadTestMaze("01-straight.txt"), images);
    robot.runUntil(500 * sim::kMillisecond);
    EXPECT_TRUE(robot.crash().has_value());
    EXPECT_LT(robot.now(), 500 * sim::kMillisecond) << "the robot stops at the crash";
    return robot.crash().value_or(Crash{});
}

TEST(Crashes, AJumpPastTheProgramIsReportedWithUnitPcAndTime)
{
    const Crash crash = crashOf(Unit::Control, "crash_bad_jump_atmega1284p.elf");
    EXPECT_EQ(crash.unit, "control");
    EXPECT_EQ(crash.pc, 0x1E000u); // the pointer's word address 0xF000
    EXPECT_GT(crash.at, 0);
    EXPECT_NE(crash.reason.find("outside the program"), std::string::npos) << crash.reason;
    const std::string text = crash.describe();
    EXPECT_NE(text.find("control unit crashed after 0.00"), std::string::npos) << text;
    EXPECT_NE(text.find("PC 0x1e000"), std::string::npos) << text;
}

TEST(Crashes, SleepWithInterruptsOffIsReported)
{
    const Crash crash = crashOf(Unit::Sensor, "crash_sleep_atmega1284p.elf");
    EXPECT_EQ(crash.unit, "sensor");
    EXPECT_NE(crash.reason.find("SLEEP with interrupts disabled"), std::string::npos) << crash.reason;
    EXPECT_GT(crash.pc, 0u);
}

TEST(Crashes, ACallThroughANullPointerIsReportedAtTheResetVector)
{
    const Crash crash = crashOf(Unit::Comm, "crash_null_call_atmega1284p.elf");
    EXPECT_EQ(crash.unit, "comm");
    EXPECT_EQ(crash.pc, 0u);
    EXPECT_GT(crash.at, 0);
    EXPECT_NE(crash.reason.find("reset vector"), std::string::npos) << crash.reason;
}

TEST(Crashes, AStackOverflowIntoBssIsReported)
{
    const Crash crash = crashOf(Unit::Sensor, "crash_stack_overflow_atmega1284p.elf");
    EXPECT_EQ(crash.unit, "sensor");
    EXPECT_NE(crash.reason.find("stack overflow"), std::string::npos) << crash.reason;
    EXPECT_GT(crash.at, 0);
}

TEST(Crashes, TheProgramsExitWithThreeAndSayWhichChip)
{
    const auto run = ronny::test::runProcess({RONNY_EMU_PROGRAM, "run", "--maze", bundledMaze("01-straight.txt"),
                                             "--seconds", "1", "--comm", testImage("crash_sleep_atmega1284p.elf")});
    EXPECT_EQ(run.exitStatus, 3);
    EXPECT_NE(run.err.find("comm unit crashed after"), std::string::npos) << run.err;
    EXPECT_NE(run.err.find(", PC 0x"), std::string::npos) << run.err;
}

} // namespace
} // namespace ronny::emu::test

namespace ronny::emu::test {
namespace {

// Not a crash, but bad input all the same: a PC that writes faster than
// 115200 baud. The line takes what a UART's buffer holds, and every byte
// it took reaches the communication unit's receiver intact.
TEST(BadInput, APcFasterThanTheLinkIsHeldBackNotQueuedWithoutEnd)
{
    EmulatedRobot robot(loadTestMaze("01-straight.txt"), projectImages());
    robot.runUntil(50 * sim::kMillisecond); // the unit's UART is on
    const std::vector<uint8_t> flood(10000, 0x55);
    const size_t taken = robot.pcWrite(flood);
    EXPECT_EQ(taken, PcSerialLine::kMaxBacklog);
    robot.runUntil(70 * sim::kMillisecond);
    EXPECT_EQ(robot.peripherals(Unit::Comm).usart.framesReceived(), taken);
    EXPECT_EQ(robot.peripherals(Unit::Comm).usart.receiveErrors(), 0u);
}

} // namespace
} // namespace ronny::emu::test
