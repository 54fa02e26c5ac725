// The `ronny` commands against hostile input and a hostile output: JSON of
// the wrong types, numbers no double holds, endless inputs, directories,
// binary mazes, a full disk (/dev/full), an unwritable --record path. Each
// must end with a message naming the file and the reason and a non-zero
// status, in bounded memory, never with an abort. Runs the real binary.
#include <gtest/gtest.h>

#include <chrono>
#include <sstream>
#include <string>
#include <vector>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include "protocol/ronny_protocol.h"
#include "recording/record_encoding.hpp"
#include "tests/cli/ronny_command.hpp"
#include "tests/support/process_runner.hpp"
#include "tests/support/recording_files.hpp"

namespace ronny::recording {
namespace {

using ronny::test::ProcessResult;
using ronny::test::runProcess;
using ronny::test::writeFile;

using ronny::test::kRonny;
const std::string kMaze = std::string(RONNY_MAZES_DIR) + "/02-turns.txt";

std::size_t countLines(const std::string &text)
{
    std::size_t lines = 0;
    for (char c : text)
        lines += c == '\n';
    return lines;
}

using ronny::test::contains;

class HostileInput : public ::testing::Test {
protected:
    std::string dir = testing::scratchDirectory(
        std::string("hostile-") + ::testing::UnitTest::GetInstance()->current_test_info()->name());
    std::string file(const std::string &name) const { return dir + "/" + name; }

    ProcessResult ronny(const std::vector<std::string> &args, const std::string &stdinPath = "/dev/null") const
    {
        std::vector<std::string> argv = {kRonny};
        argv.insert(argv.end(), args.begin(), args.end());
        return runProcess(argv, stdinPath);
    }
    // The command with its standard output on /dev/full.
    ProcessResult ronnyIntoFullDisk(const std::string &args) const
    {
        return runProcess({"/bin/sh", "-c", "\"$0\" " + args + " > /dev/full", kRonny});
    }
    ProcessResult encodeLines(const std::string &text) const
    {
        writeFile(file("in.jsonl"), text);
        return ronny({"encode", file("in.jsonl")});
    }
};

TEST_F(HostileInput, EncodeRefusesJsonOfTheWrongTypesWithoutAborting)
{
    const std::string fiveMegabyteNumber = R"({"type":"position","x":)" + std::string(5 * 1024 * 1024, '7') + R"(,"y":1})";
    const auto result = encodeLines(R"({"type":5})"
                                    "\n"
                                    R"({"type":["position"]})"
                                    "\n"
                                    R"({"type":"position","x":1e999,"y":1})"
                                    "\n"
                                    R"({"type":"error","byte":7})"
                                    "\n" +
                                    fiveMegabyteNumber + "\n");
    EXPECT_EQ(result.exitStatus, 1) << result.err;
    EXPECT_TRUE(result.out.empty());
    EXPECT_TRUE(contains(result.err, "in.jsonl:1: missing \"type\"")) << result.err;
    EXPECT_TRUE(contains(result.err, "in.jsonl:2: missing \"type\"")) << result.err;
    EXPECT_TRUE(contains(result.err, "in.jsonl:3: not valid JSON")) << result.err;
    EXPECT_TRUE(contains(result.err, "in.jsonl:4: error line without \"byte\"")) << result.err;
    EXPECT_TRUE(contains(result.err, "in.jsonl:5: line longer than 4096 bytes")) << result.err;
}

TEST_F(HostileInput, EncodeShowsAnOutOfRangeNumberAsWritten)
{
    const auto result = encodeLines(R"({"type":"position","x":18446744073709551615,"y":1})"
                                    "\n"
                                    R"({"type":"position","x":-9223372036854775808,"y":1})"
                                    "\n");
    EXPECT_EQ(result.exitStatus, 1);
    EXPECT_TRUE(contains(result.err, "\"x\" = 18446744073709551615 is outside 0..")) << result.err;
    EXPECT_TRUE(contains(result.err, "\"x\" = -9223372036854775808 is outside 0..")) << result.err;
}

TEST_F(HostileInput, EncodeOfAnEndlessLineStopsWithAMessage)
{
    const auto result = ronny({"encode", "/dev/zero"});
    EXPECT_EQ(result.exitStatus, 1);
    EXPECT_TRUE(contains(result.err, "/dev/zero:1: line longer than 4096 bytes")) << result.err;
}

TEST_F(HostileInput, EncodeShowsAnUnknownTypeWholeWithItsControlCharactersEscaped)
{
    const auto result = encodeLines(R"({"type":"fl\u0000y\u001b[2J"})"
                                    "\n");
    EXPECT_EQ(result.exitStatus, 1);
    EXPECT_TRUE(contains(result.err, R"(in.jsonl:1: unknown message type "fl\u0000y\u001b[2J")"
                                     "\n"))
        << result.err;
}

TEST_F(HostileInput, EncodeListsTheFirstTwentyProblemsAndCountsTheRest)
{
    std::string text;
    for (int i = 0; i < 50; ++i)
        text += "{\"type\":\"nonsense\"}\n";
    const auto result = encodeLines(text);
    EXPECT_EQ(result.exitStatus, 1);
    EXPECT_EQ(countLines(result.err), 22u) << result.err;
    EXPECT_TRUE(contains(result.err, "in.jsonl:20: unknown message type")) << result.err;
    EXPECT_FALSE(contains(result.err, "in.jsonl:21:")) << result.err;
    EXPECT_TRUE(contains(result.err, "30 more problems not shown")) << result.err;
}

TEST_F(HostileInput, ADirectoryAsFileIsRefusedWithTheReason)
{
    for (const auto &args : std::vector<std::vector<std::string>>{
             {"encode", dir}, {"decode", dir}, {"export", dir, "--csv"}, {"replay", dir, "--pty"}}) {
        const auto result = ronny(args);
        EXPECT_EQ(result.exitStatus, 1) << args[0];
        EXPECT_TRUE(contains(result.err, dir + ": Is a directory")) << args[0] << ": " << result.err;
    }
    const auto check = ronny({"maze", "check", dir});
    EXPECT_EQ(check.exitStatus, 1);
    EXPECT_TRUE(contains(check.out, dir + ": cannot read the file: Is a directory")) << check.out;
    const auto mission = ronny({"mission", "--maze", dir});
    EXPECT_EQ(mission.exitStatus, 2);
    EXPECT_TRUE(contains(mission.err, "ronny mission: " + dir + ": cannot read the file: Is a directory"))
        << mission.err;
}

TEST_F(HostileInput, AnEndlessMazeIsRefusedAtTheSizeLimit)
{
    const auto check = ronny({"maze", "check", "/dev/zero"});
    EXPECT_EQ(check.exitStatus, 1);
    EXPECT_TRUE(contains(check.out, "/dev/zero: the file is larger than 16384 bytes")) << check.out;
    const auto mission = ronny({"mission", "--maze", "/dev/zero"});
    EXPECT_EQ(mission.exitStatus, 2);
    EXPECT_TRUE(contains(mission.err, "ronny mission: /dev/zero: the file is larger")) << mission.err;
}

TEST_F(HostileInput, ABinaryFileAsMazeIsOneProblemNotOnePerCharacter)
{
    std::string binary;
    for (int i = 0; i < 4000; ++i)
        binary += static_cast<char>(i * 37 % 251 + 1);
    writeFile(file("binary.txt"), binary);
    const auto check = ronny({"maze", "check", file("binary.txt")});
    EXPECT_EQ(check.exitStatus, 1);
    EXPECT_EQ(countLines(check.out), 2u) << check.out;
    EXPECT_TRUE(contains(check.out, file("binary.txt") + ":1:1: not a maze file: ")) << check.out;
    const auto sim = ronny({"sim", "--maze", file("binary.txt"), "--pty"});
    EXPECT_EQ(sim.exitStatus, 2);
    EXPECT_EQ(countLines(sim.err), 1u) << sim.err;
    EXPECT_EQ(sim.err.rfind("ronny sim: ", 0), 0u) << sim.err;
}

TEST_F(HostileInput, ATextFileAsMazeIsOneProblemNamingTheFirstCharacter)
{
    writeFile(file("letter.txt"), "Dear robot,\nplease find the goal.\n");
    const auto check = ronny({"maze", "check", file("letter.txt")});
    EXPECT_EQ(check.exitStatus, 1);
    EXPECT_TRUE(contains(check.out, file("letter.txt") + ":1:1: not a maze file: 31 of its 32 characters are no "
                                                         "square (a maze has only # . G S; the first here is 'D')"))
        << check.out;
}

TEST_F(HostileInput, AMazeWithManyTyposListsTwentyProblemsAndCountsTheRest)
{
    std::string maze;
    for (int row = 0; row < 50; ++row)
        maze += "#x########\n";
    writeFile(file("typos.txt"), maze);
    const auto check = ronny({"maze", "check", file("typos.txt")});
    EXPECT_EQ(check.exitStatus, 1);
    EXPECT_EQ(countLines(check.out), 22u) << check.out;
    EXPECT_TRUE(contains(check.out, file("typos.txt") + ":20:2: unknown character 'x' (use # . G S)")) << check.out;
    EXPECT_TRUE(contains(check.out, "30 more problems not shown")) << check.out;
    const auto sim = ronny({"sim", "--maze", file("typos.txt"), "--pty"});
    EXPECT_EQ(sim.exitStatus, 2);
    EXPECT_EQ(countLines(sim.err), 21u) << sim.err;
}

TEST_F(HostileInput, AMazeProblemWithANulNamesItsCode)
{
    writeFile(file("nul.txt"), std::string("#G#\n#\0#\n#S#\n", 12));
    const auto check = ronny({"maze", "check", file("nul.txt")});
    EXPECT_EQ(check.exitStatus, 1);
    EXPECT_TRUE(contains(check.out, file("nul.txt") + ":2:2: unknown character 0x00 (use # . G S)")) << check.out;
}

TEST_F(HostileInput, EveryCommandReportsAFullDisk)
{
    testing::writeRecording(file("s.ronnyrec"), SessionHeader{}, testing::smallSession());
    writeFile(file("in.jsonl"), R"({"type":"position","x":3,"y":29})"
                                "\n");
    const std::vector<std::pair<std::string, std::string>> commands = {
        {"decode", "decode '" + file("s.ronnyrec") + "'"},
        {"export", "export '" + file("s.ronnyrec") + "' --csv"},
        {"encode", "encode '" + file("in.jsonl") + "'"},
        {"maze", "maze generate --seed 3"},
        {"maze", "maze check '" + kMaze + "'"},
        {"mission", "mission --maze '" + kMaze + "' --json"},
    };
    for (const auto &[name, args] : commands) {
        const auto result = ronnyIntoFullDisk(args);
        EXPECT_NE(result.exitStatus, 0) << args;
        EXPECT_TRUE(contains(result.err, "ronny " + name + ": cannot write the output: No space left on device"))
            << args << ": " << result.err;
        EXPECT_FALSE(contains(result.err, "rows")) << args << ": " << result.err;
    }
}

TEST_F(HostileInput, MissionRefusesAnUnwritableRecordPathBeforeItRuns)
{
    const auto start = std::chrono::steady_clock::now();
    const auto result = ronny({"mission", "--maze", kMaze, "--record", dir + "/no/such/dir/m.ronnyrec", "--trace"});
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    EXPECT_EQ(result.exitStatus, 1);
    // The path once, the reason once.
    EXPECT_TRUE(contains(result.err, "ronny mission: cannot write " + dir +
                                         "/no/such/dir/m.ronnyrec: No such file or directory\n"))
        << result.err;
    // --trace prints a line per simulated slice: none came, so the mission never ran.
    EXPECT_EQ(countLines(result.err), 1u) << result.err;
    EXPECT_TRUE(result.out.empty());
    std::printf("[ measure  ] refused after %.3f s\n", seconds);
}

TEST_F(HostileInput, DecodePrintsRecordsWhileTheFileIsStillComing)
{
    const std::string fifo = file("live.fifo");
    ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
    ronny::test::BackgroundProcess decode({kRonny, "decode", fifo});
    const int writer = ::open(fifo.c_str(), O_WRONLY);
    ASSERT_GE(writer, 0);
    const std::vector<uint8_t> bytes = testing::writeRecording(file("s.ronnyrec"), SessionHeader{}, testing::smallSession());
    // Everything but the last byte: the records before the last are complete.
    ASSERT_EQ(::write(writer, bytes.data(), bytes.size() - 1), static_cast<ssize_t>(bytes.size() - 1));
    const std::string first = decode.readLine(std::chrono::seconds(10));
    EXPECT_TRUE(contains(first, "\"type\":\"manual_mode\"")) << first;
    ASSERT_EQ(::write(writer, bytes.data() + bytes.size() - 1, 1), 1);
    ::close(writer);
    EXPECT_EQ(decode.wait(std::chrono::seconds(10)), 0);
}

} // namespace
} // namespace ronny::recording
