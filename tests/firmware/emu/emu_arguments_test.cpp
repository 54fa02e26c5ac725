// ronny-emu's numeric options: a value it cannot honour exactly (infinite,
// not a number, negative, beyond the longest run, or not plainly written)
// is refused with exit status 2 and a message that repeats it, before
// anything runs; the limits themselves are accepted.
#include <gtest/gtest.h>

#include <fstream>

#include "tests/firmware/emu/emu_test_support.hpp"
#include "tests/support/process_runner.hpp"

namespace ronny::emu::test {
namespace {

ronny::test::ProcessResult runEmu(const std::vector<std::string> &options)
{
    std::vector<std::string> argv = {RONNY_EMU_PROGRAM, "run", "--maze", bundledMaze("01-straight.txt")};
    argv.insert(argv.end(), options.begin(), options.end());
    return ronny::test::runProcess(argv);
}

TEST(Arguments, SecondsThatCannotBeRunAreRefused)
{
    for (const char *option : {"--seconds", "--start-after"}) {
        for (const char *value : {"inf", "-inf", "infinity", "nan", "1e30", "1000000.5", "-1", "-0.5", "", " 5", "5 ",
                                  "+5", "0x10", "5s", "1,5"}) {
            const auto result = runEmu({"--seconds", "0.01", option, value});
            EXPECT_EQ(result.exitStatus, 2) << option << " " << value;
            const std::string expected =
                std::string("ronny-emu: ") + option + " must be a number of seconds from 0 to 1000000, not \"" + value + "\"";
            EXPECT_NE(result.err.find(expected), std::string::npos) << result.err;
            EXPECT_TRUE(result.out.empty()) << "nothing ran: " << result.out;
        }
    }
}

TEST(Arguments, TheLimitsThemselvesAreAccepted)
{
    const auto none = runEmu({"--seconds", "0"});
    EXPECT_EQ(none.exitStatus, 0) << none.err;
    EXPECT_NE(none.out.find("emulated:   0.000 s"), std::string::npos) << none.out;
    const auto brief = runEmu({"--seconds", "1e-2", "--start-after", "0"});
    EXPECT_EQ(brief.exitStatus, 0) << brief.err;
    EXPECT_NE(brief.out.find("emulated:   0.010 s"), std::string::npos) << brief.out;
}

TEST(Arguments, SeedsThatAreNoWholeNumberAreRefused)
{
    for (const char *value : {"-1", "18446744073709551616", "1.5", "", "0x10", " 1"}) {
        const auto result = runEmu({"--seconds", "0", "--seed", value});
        EXPECT_EQ(result.exitStatus, 2) << value;
        EXPECT_NE(result.err.find(std::string("--seed must be a whole number, not \"") + value + "\""),
                  std::string::npos)
            << result.err;
    }
    const auto largest = runEmu({"--seconds", "0", "--seed", "18446744073709551615"});
    EXPECT_EQ(largest.exitStatus, 0) << largest.err;
}

TEST(Arguments, ARobotProfileIsFoundByNameAndABadOneIsRefusedWithItsLine)
{
    const auto measured = runEmu({"--seconds", "0.01", "--robot", "2015-measured"});
    EXPECT_EQ(measured.exitStatus, 0) << measured.err;
    const std::string profile = workPath("bad-robot.txt");
    std::ofstream(profile) << "; a robot\nencoders twisted\n";
    const auto bad = runEmu({"--seconds", "0.01", "--robot", profile});
    EXPECT_EQ(bad.exitStatus, 2);
    EXPECT_NE(bad.err.find("ronny-emu: " + profile + ":2: encoders is straight|crossed, not \"twisted\""),
              std::string::npos)
        << bad.err;
    EXPECT_TRUE(bad.out.empty()) << "nothing ran: " << bad.out;
}

} // namespace
} // namespace ronny::emu::test
