// The `ronny` commands' outputs as a careful tool treats them: decode stops
// at the first write that fails (a full disk, a closed pipe with SIGPIPE
// ignored, as under systemd) with status 1; encode writes each frame as its
// line comes in; --help and --version into a full disk fail; `mission
// --record` says a write failure once and cleanly (status 1, not the usage
// status 2) and keeps an existing file unless --force. Runs the real binary.
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <csignal>
#include <string>
#include <thread>
#include <vector>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include "protocol/ronny_protocol.h"
#include "recording/reader.hpp"
#include "recording/record_encoding.hpp"
#include "tests/cli/ronny_command.hpp"
#include "tests/support/process_runner.hpp"
#include "tests/support/recording_files.hpp"

namespace ronny::recording {
namespace {

using ronny::test::BackgroundProcess;
using ronny::test::kRonny;
using ronny::test::ProcessResult;
using ronny::test::runProcess;
using ronny::test::writeFile;

const std::string kMissionMaze = std::string(RONNY_MAZES_DIR) + "/02-turns.txt";

using ronny::test::contains;

double secondsSince(std::chrono::steady_clock::time_point start)
{
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

class OutputFailure : public ::testing::Test {
protected:
    std::string dir = testing::scratchDirectory(
        std::string("output-") + ::testing::UnitTest::GetInstance()->current_test_info()->name());
    std::string file(const std::string &name) const { return dir + "/" + name; }

    // A shell line with "$0" for the binary; `timeout` ends what would run
    // for ever (status 124), so a regression fails instead of hanging.
    static ProcessResult shell(const std::string &line)
    {
        return runProcess({"/bin/bash", "-c", line, kRonny});
    }
    static ProcessResult ronny(const std::vector<std::string> &args)
    {
        std::vector<std::string> argv = {kRonny};
        argv.insert(argv.end(), args.begin(), args.end());
        return runProcess(argv);
    }
};

TEST_F(OutputFailure, DecodeOfAnEndlessStreamIntoAFullDiskStopsAtTheFirstFailedWrite)
{
    const auto start = std::chrono::steady_clock::now();
    const auto result = shell("timeout 60 \"$0\" decode /dev/zero > /dev/full");
    EXPECT_EQ(result.exitStatus, 1) << result.err;
    EXPECT_TRUE(contains(result.err, "ronny decode: cannot write the output: No space left on device")) << result.err;
    std::printf("[ measure  ] decode /dev/zero > /dev/full ended after %.3f s\n", secondsSince(start));
}

TEST_F(OutputFailure, DecodeIntoAClosedPipeWithSigpipeIgnoredEnds)
{
    const auto result = shell("trap '' PIPE; timeout 60 \"$0\" decode /dev/zero | head -1 > /dev/null; "
                              "exit ${PIPESTATUS[0]}");
    EXPECT_EQ(result.exitStatus, 1) << result.err;
    EXPECT_TRUE(contains(result.err, "ronny decode: cannot write the output: Broken pipe")) << result.err;
}

// An endless recording (records written into a FIFO for as long as anyone
// reads it): decode must stop reading once its output has failed.
TEST_F(OutputFailure, DecodeOfAnEndlessRecordingIntoAFullDiskStops)
{
    std::signal(SIGPIPE, SIG_IGN); // the writer below sees EPIPE when decode goes
    const std::string fifo = file("live.fifo");
    ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
    BackgroundProcess decode({"/bin/sh", "-c", "exec \"$0\" decode \"$1\" > /dev/full", kRonny, fifo});
    const int writer = ::open(fifo.c_str(), O_WRONLY);
    ASSERT_GE(writer, 0);
    const std::vector<uint8_t> header = encodeHeader(SessionHeader{});
    std::vector<uint8_t> records;
    uint8_t frame[RONNY_MAX_FRAME];
    const std::size_t length = ronny_pack_position(frame, sizeof frame, 3, 4);
    for (uint64_t t = 0; t < 1000; ++t)
        encodeRecord(records, Direction::Received, t, frame, length);
    std::atomic<uint64_t> written{0};
    std::thread feeder([&] {
        bool open = ::write(writer, header.data(), header.size()) > 0;
        while (open && written < (1ull << 30)) {
            const ssize_t got = ::write(writer, records.data(), records.size());
            open = got > 0;
            written += open ? static_cast<uint64_t>(got) : 0;
        }
        ::close(writer);
    });
    const int status = decode.wait(std::chrono::seconds(60));
    if (status < 0)
        decode.stop(); // unblocks the feeder
    feeder.join();
    EXPECT_EQ(status, 1);
    std::printf("[ measure  ] decode stopped after %.1f MB of an endless recording\n",
                static_cast<double>(written.load()) / 1e6);
    EXPECT_LT(written.load(), 64ull << 20) << "it read on after the output failed";
}

TEST_F(OutputFailure, EncodeWritesEachFrameAsItsLineComesIn)
{
    const std::string fifo = file("lines.fifo");
    ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
    BackgroundProcess encode({kRonny, "encode", fifo});
    const int writer = ::open(fifo.c_str(), O_WRONLY);
    ASSERT_GE(writer, 0);
    uint8_t frame[RONNY_MAX_FRAME];
    for (uint8_t x = 1; x <= 3; ++x) {
        const std::string line = R"({"type":"position","x":)" + std::to_string(x) + R"(,"y":29})" "\n";
        ASSERT_EQ(::write(writer, line.data(), line.size()), static_cast<ssize_t>(line.size()));
        const std::size_t length = ronny_pack_position(frame, sizeof frame, x, 29);
        // The input stays open: the frame must come before its end.
        EXPECT_EQ(encode.readBytes(length, std::chrono::seconds(10)),
                  std::string(reinterpret_cast<const char *>(frame), length))
            << "line " << int(x);
    }
    ::close(writer);
    EXPECT_EQ(encode.wait(std::chrono::seconds(10)), 0);
}

TEST_F(OutputFailure, EncodeWritesTheGoodLinesAndLeavesOutTheBadOnes)
{
    writeFile(file("in.jsonl"), "{\"type\":\"drive_forward\"}\n{\"type\":\"fly\"}\n{\"type\":\"turn_left\"}\n");
    const auto result = ronny({"encode", file("in.jsonl")});
    EXPECT_EQ(result.exitStatus, 1);
    uint8_t forward[RONNY_MAX_FRAME];
    uint8_t left[RONNY_MAX_FRAME];
    const std::size_t forwardLength = ronny_pack_drive_forward(forward, sizeof forward);
    const std::size_t leftLength = ronny_pack_turn_left(left, sizeof left);
    EXPECT_EQ(result.out, std::string(reinterpret_cast<const char *>(forward), forwardLength) +
                              std::string(reinterpret_cast<const char *>(left), leftLength));
    EXPECT_TRUE(contains(result.err, "in.jsonl:2: unknown message type \"fly\"")) << result.err;
    EXPECT_TRUE(contains(result.err, "1 line(s) could not be encoded and were left out")) << result.err;
}

TEST_F(OutputFailure, EncodeIntoAFullDiskStopsReading)
{
    const auto result = shell("yes '{\"type\":\"drive_forward\"}' | timeout 60 \"$0\" encode - > /dev/full");
    EXPECT_EQ(result.exitStatus, 1) << result.err;
    EXPECT_TRUE(contains(result.err, "ronny encode: cannot write the output: No space left on device")) << result.err;
}

TEST_F(OutputFailure, HelpAndVersionIntoAFullDiskFail)
{
    for (const std::string args : {"--help", "--version", "decode --help", "encode --help", "export --help",
                                   "replay --help", "maze --help", "sim --help", "mission --help", "emu --help"}) {
        const auto result = shell("\"$0\" " + args + " > /dev/full");
        EXPECT_EQ(result.exitStatus, 1) << args;
        EXPECT_TRUE(contains(result.err, "cannot write the output: No space left on device")) << args << ": " << result.err;
    }
    for (const std::string command : {"decode", "encode", "export", "replay"}) {
        const auto help = ronny({command, "--help"});
        EXPECT_EQ(help.exitStatus, 0) << command << ": " << help.err;
        EXPECT_EQ(help.out.rfind("usage: ronny " + command + " ", 0), 0u) << help.out;
    }
}

TEST_F(OutputFailure, MissionRecordIntoAFullDiskSaysSoOnce)
{
    const auto result = ronny({"mission", "--maze", kMissionMaze, "--record", "/dev/full"});
    EXPECT_EQ(result.exitStatus, 1) << result.err;
    EXPECT_EQ(result.err, "ronny mission: cannot write /dev/full: No space left on device\n");
    EXPECT_TRUE(result.out.empty());
}

TEST_F(OutputFailure, MissionRecordKeepsAnExistingFileUnlessForced)
{
    const std::string path = file("kept.ronnyrec");
    writeFile(path, "a file someone wants\n");
    const auto refused = ronny({"mission", "--maze", kMissionMaze, "--record", path});
    EXPECT_EQ(refused.exitStatus, 1);
    EXPECT_EQ(refused.err, "ronny mission: " + path + " exists (give --force to replace it)\n");
    EXPECT_EQ(ronny::test::readFile(path), "a file someone wants\n");

    const auto forced = ronny({"mission", "--maze", kMissionMaze, "--record", path, "--force", "--json"});
    EXPECT_EQ(forced.exitStatus, 0) << forced.err;
    const Recording recording = readRecordingFile(path);
    ASSERT_TRUE(recording.readable());
    EXPECT_TRUE(recording.damage.empty());
    EXPECT_GT(recording.records.size(), 10u);

    // A device is no file to keep: /dev/null takes the recording.
    const auto intoNull = ronny({"mission", "--maze", kMissionMaze, "--record", "/dev/null", "--json"});
    EXPECT_EQ(intoNull.exitStatus, 0) << intoNull.err;
}

} // namespace
} // namespace ronny::recording
