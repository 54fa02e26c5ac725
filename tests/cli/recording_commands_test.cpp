// The `ronny` commands on recordings: decode with "t"/"dir", export CSV,
// replay into a pseudo-terminal, and damaged files. Runs the real binary.
#include <gtest/gtest.h>

#include <chrono>
#include <nlohmann/json.hpp>
#include <sstream>

#include <fcntl.h>
#include <poll.h>
#include <termios.h>
#include <unistd.h>

#include "protocol/ronny_protocol.h"
#include "recording/format.hpp"
#include "recording/reader.hpp"
#include "tests/cli/ronny_command.hpp"
#include "tests/support/process_runner.hpp"
#include "tests/support/recording_files.hpp"

namespace ronny::recording {
namespace {

using ronny::test::runProcess;

using ronny::test::kRonny;

std::vector<nlohmann::json> jsonLines(const std::string &text)
{
    std::vector<nlohmann::json> lines;
    std::istringstream in(text);
    std::string line;
    while (std::getline(in, line))
        lines.push_back(nlohmann::json::parse(line));
    return lines;
}

std::vector<uint8_t> frameOf(size_t (*pack)(uint8_t *, size_t))
{
    uint8_t frame[RONNY_MAX_FRAME];
    return std::vector<uint8_t>(frame, frame + pack(frame, sizeof frame));
}

std::vector<uint8_t> relay(std::initializer_list<uint16_t> mm)
{
    uint8_t frame[RONNY_MAX_FRAME];
    return std::vector<uint8_t>(frame, frame + ronny_pack_sensor_relay(frame, sizeof frame,
                                                                     std::vector<uint16_t>(mm).data()));
}

std::vector<uint8_t> odometry(int8_t mm, int8_t deg)
{
    uint8_t frame[RONNY_MAX_FRAME];
    return std::vector<uint8_t>(frame, frame + ronny_pack_odometry(frame, sizeof frame, mm, deg));
}

class CliTest : public ::testing::Test {
protected:
    std::string dir = testing::scratchDirectory(
        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    std::string file(const std::string &name) const { return dir + "/" + name; }
};

TEST_F(CliTest, DecodeAddsTimeAndDirectionToEveryLine)
{
    testing::writeRecording(file("s.ronnyrec"), SessionHeader{}, testing::smallSession());
    const auto result = runProcess({kRonny, "decode", file("s.ronnyrec")});
    EXPECT_EQ(result.exitStatus, 0) << result.err;
    const auto lines = jsonLines(result.out);
    ASSERT_EQ(lines.size(), 6u);
    EXPECT_EQ(lines[0]["t"], 0.1);
    EXPECT_EQ(lines[0]["dir"], "rx");
    EXPECT_EQ(lines[0]["type"], "manual_mode");
    EXPECT_EQ(lines[1]["t"], 0.15);
    EXPECT_EQ(lines[1]["dir"], "tx");
    EXPECT_EQ(lines[1]["type"], "drive_forward");
    EXPECT_EQ(lines[2]["type"], "sensor_relay");
    EXPECT_EQ(lines[2]["front"], 850);
    EXPECT_EQ(lines[2]["offset"], 1); // offset in the rx stream
    EXPECT_EQ(lines[3]["distance_mm"], 12);
    EXPECT_EQ(lines[4]["type"], "set_kp");
    EXPECT_EQ(lines[4]["offset"], 1); // offset in the tx stream
    EXPECT_EQ(lines[5]["t"], 0.4);
    EXPECT_EQ(lines[5]["x"], 16);
    EXPECT_NE(result.err.find("rx: "), std::string::npos);
}

TEST_F(CliTest, DecodeOfTheRawRxStreamGivesTheSameLinesWithoutTimes)
{
    std::vector<uint8_t> raw;
    for (const auto &chunk : testing::smallSession())
        if (chunk.direction == Direction::Received)
            raw.insert(raw.end(), chunk.bytes.begin(), chunk.bytes.end());
    testing::writeBytes(file("raw.bin"), raw);
    testing::writeRecording(file("s.ronnyrec"), SessionHeader{}, testing::smallSession());
    const auto rawLines = jsonLines(runProcess({kRonny, "decode", file("raw.bin")}).out);
    auto recorded = jsonLines(runProcess({kRonny, "decode", file("s.ronnyrec")}).out);
    std::vector<nlohmann::json> rxLines;
    for (auto &line : recorded) {
        if (line["dir"] != "rx")
            continue;
        line.erase("t");
        line.erase("dir");
        rxLines.push_back(line);
    }
    ASSERT_EQ(rawLines.size(), 4u);
    EXPECT_EQ(rawLines, rxLines);
    EXPECT_FALSE(rawLines[0].contains("t"));
}

TEST_F(CliTest, DecodeReadsARecordingFromStdin)
{
    testing::writeRecording(file("s.ronnyrec"), SessionHeader{}, testing::smallSession());
    const auto result = runProcess({"/bin/sh", "-c", "\"$0\" decode - < \"$1\"", kRonny, file("s.ronnyrec")});
    EXPECT_EQ(result.exitStatus, 0) << result.err;
    const auto lines = jsonLines(result.out);
    ASSERT_EQ(lines.size(), 6u);
    EXPECT_EQ(lines[5]["dir"], "rx");
}

TEST_F(CliTest, DecodeOfACutFileDecodesUpToTheDamageAndNamesItsOffset)
{
    auto bytes = testing::writeRecording(file("s.ronnyrec"), SessionHeader{}, testing::smallSession());
    const Recording whole = parseRecording(bytes.data(), bytes.size());
    const uint64_t lastRecord = whole.records.back().fileOffset;
    bytes.resize(lastRecord + 4);
    testing::writeBytes(file("cut.ronnyrec"), bytes);
    const auto result = runProcess({kRonny, "decode", file("cut.ronnyrec")});
    EXPECT_EQ(result.exitStatus, 0);
    EXPECT_EQ(jsonLines(result.out).size(), 5u);
    EXPECT_NE(result.err.find("damaged at byte " + std::to_string(lastRecord) + " (4 bytes skipped)"),
              std::string::npos)
        << result.err;
}

TEST_F(CliTest, DecodeOfAFileCutInsideItsHeaderFailsWithTheOffset)
{
    auto bytes = testing::writeRecording(file("s.ronnyrec"), SessionHeader{}, testing::smallSession());
    bytes.resize(format::kMagicSize + 3);
    testing::writeBytes(file("cut.ronnyrec"), bytes);
    const auto result = runProcess({kRonny, "decode", file("cut.ronnyrec")});
    EXPECT_EQ(result.exitStatus, 1);
    EXPECT_TRUE(result.out.empty());
    EXPECT_NE(result.err.find("damaged at byte 0"), std::string::npos) << result.err;
    EXPECT_NE(result.err.find("file ends inside the header"), std::string::npos);
}

TEST_F(CliTest, ExportWritesOneRowPerSensorMessage)
{
    uint8_t readings[RONNY_MAX_FRAME];
    const uint16_t mm40[RONNY_IR_COUNT] = {71, 72, 73, 74, 891};
    const std::size_t length40 = ronny_pack_sensor_readings(readings, sizeof readings, mm40);
    std::vector<sample::Chunk> chunks = {
        {Direction::Received, 200000, relay({120, 0, 300, 65535, 850})},
        {Direction::Received, 250000, odometry(12, 0)},
        {Direction::Sent, 260000, frameOf(ronny_pack_drive_forward)},
        {Direction::Received, 300000, odometry(-2, 5)},
        {Direction::Received, 1400500, relay({130, 140, 150, 160, 170})},
        {Direction::Received, 2000000, std::vector<uint8_t>(readings, readings + length40)},
    };
    testing::writeRecording(file("s.ronnyrec"), SessionHeader{}, chunks);
    const auto result = runProcess({kRonny, "export", file("s.ronnyrec"), "--csv"});
    EXPECT_EQ(result.exitStatus, 0) << result.err;
    EXPECT_EQ(result.out,
              "t_s,left_rear_mm,left_front_mm,right_front_mm,right_rear_mm,front_mm,driven_mm\n"
              "0.200000,120,,300,,850,0\n"
              "1.400500,130,140,150,160,170,10\n"
              "2.000000,71,72,73,74,891,10\n");
}

TEST_F(CliTest, ExportReadsThe2015DialectsOdometry)
{
    // The 2015 robot relays readings under 0x40 and 0x41 with one data byte.
    uint8_t frame[RONNY_MAX_FRAME];
    const std::size_t odometryLength = ronny_pack_odometry_2015(frame, sizeof frame, 100);
    std::vector<uint8_t> odometry2015(frame, frame + odometryLength);
    const uint16_t mm[RONNY_IR_COUNT] = {100, 101, 102, 103, 104};
    const std::size_t readingsLength = ronny_pack_sensor_readings(frame, sizeof frame, mm);
    testing::writeRecording(file("s.ronnyrec"), SessionHeader{},
                            {{Direction::Received, 10, odometry2015},
                             {Direction::Received, 20, odometry2015},
                             {Direction::Received, 30, std::vector<uint8_t>(frame, frame + readingsLength)}});
    const auto result = runProcess({kRonny, "export", "--dialect", "2015", file("s.ronnyrec"), "--csv"});
    EXPECT_EQ(result.exitStatus, 0) << result.err;
    EXPECT_EQ(result.out,
              "t_s,left_rear_mm,left_front_mm,right_front_mm,right_rear_mm,front_mm,driven_mm\n"
              "0.000030,100,101,102,103,104,200\n");
}

TEST_F(CliTest, ExportSkipsADamagedRecordAndSaysWhere)
{
    auto bytes = testing::writeRecording(
        file("s.ronnyrec"), SessionHeader{},
        {{Direction::Received, 100000, relay({100, 100, 100, 100, 100})},
         {Direction::Received, 200000, relay({200, 200, 200, 200, 200})},
         {Direction::Received, 300000, relay({300, 300, 300, 300, 300})}});
    const Recording whole = parseRecording(bytes.data(), bytes.size());
    const uint64_t second = whole.records[1].fileOffset;
    bytes[second + format::kRecordPrefixSize + 2] ^= 0xFF;
    testing::writeBytes(file("damaged.ronnyrec"), bytes);
    const auto result = runProcess({kRonny, "export", file("damaged.ronnyrec"), "--csv"});
    EXPECT_EQ(result.exitStatus, 0);
    EXPECT_EQ(result.out,
              "t_s,left_rear_mm,left_front_mm,right_front_mm,right_rear_mm,front_mm,driven_mm\n"
              "0.100000,100,100,100,100,100,0\n"
              "0.300000,300,300,300,300,300,0\n");
    EXPECT_NE(result.err.find("damaged at byte " + std::to_string(second)), std::string::npos)
        << result.err;
    EXPECT_NE(result.err.find("checksum mismatch"), std::string::npos);
}

TEST_F(CliTest, ExportRefusesARawStreamAndBadArguments)
{
    testing::writeBytes(file("raw.bin"), relay({1, 2, 3, 4, 5}));
    const auto raw = runProcess({kRonny, "export", file("raw.bin"), "--csv"});
    EXPECT_EQ(raw.exitStatus, 1);
    EXPECT_NE(raw.err.find("not a Ronny recording"), std::string::npos) << raw.err;
    EXPECT_EQ(runProcess({kRonny, "export", file("raw.bin")}).exitStatus, 2);
    EXPECT_EQ(runProcess({kRonny, "export", "--csv"}).exitStatus, 2);
    const auto missing = runProcess({kRonny, "export", file("missing.ronnyrec"), "--csv"});
    EXPECT_EQ(missing.exitStatus, 1);
    EXPECT_NE(missing.err.find("missing.ronnyrec"), std::string::npos);
}

// Opens the replay's pseudo-terminal as a ground station would.
int openClient(const std::string &path)
{
    const int fd = ::open(path.c_str(), O_RDWR | O_NOCTTY);
    if (fd >= 0) {
        termios settings{};
        ::tcgetattr(fd, &settings);
        ::cfmakeraw(&settings);
        ::tcsetattr(fd, TCSANOW, &settings);
    }
    return fd;
}

// Reads until `expected` bytes arrived or nothing came for timeoutMs.
std::vector<uint8_t> readFromClient(int fd, std::size_t expected, int timeoutMs)
{
    std::vector<uint8_t> got;
    while (got.size() < expected) {
        pollfd entry{fd, POLLIN, 0};
        if (::poll(&entry, 1, timeoutMs) <= 0)
            break;
        uint8_t chunk[512];
        const ssize_t n = ::read(fd, chunk, sizeof chunk);
        if (n <= 0)
            break;
        got.insert(got.end(), chunk, chunk + n);
    }
    return got;
}

TEST_F(CliTest, ReplayPlaysTheReceivedBytesIntoAPseudoTerminalAtPace)
{
    std::vector<sample::Chunk> chunks;
    std::vector<uint8_t> expected;
    for (int i = 0; i <= 20; ++i) {
        const uint64_t t = static_cast<uint64_t>(i) * 100000; // 0 .. 2 s
        auto frame = relay({static_cast<uint16_t>(100 + i), 0, 0x0A0D, 0x1B03, 0x7F11}); // bytes a cooked tty would alter
        chunks.push_back({Direction::Received, t, frame});
        expected.insert(expected.end(), frame.begin(), frame.end());
        chunks.push_back({Direction::Sent, t + 50000, frameOf(ronny_pack_drive_forward)});
    }
    testing::writeRecording(file("s.ronnyrec"), SessionHeader{}, chunks);
    const double speed = 4.0;
    ronny::test::BackgroundProcess replay({kRonny, "replay", file("s.ronnyrec"), "--pty", "--speed", "4"});
    const std::string path = replay.readLine(std::chrono::seconds(10));
    ASSERT_FALSE(path.empty());
    const int client = openClient(path);
    ASSERT_GE(client, 0) << path;
    const auto start = std::chrono::steady_clock::now();
    const uint8_t command = RONNY_HDR_DRIVE_FORWARD; // ignored by the replay
    EXPECT_EQ(::write(client, &command, 1), 1);
    const auto got = readFromClient(client, expected.size(), 5000);
    const double elapsed =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    EXPECT_EQ(got, expected);
    EXPECT_EQ(replay.wait(std::chrono::seconds(10)), 0);
    ::close(client);
    // The last record is due at 2 s / 4 = 0.5 s after the start.
    EXPECT_GE(elapsed, 2.0 / speed - 0.02);
    EXPECT_LT(elapsed, 2.0 / speed + 1.0);
    std::printf("[ measure  ] replay of 2.0 s at %gx took %.3f s\n", speed, elapsed);
}

TEST_F(CliTest, ReplayOfACutFilePlaysTheIntactPartAndReportsTheDamage)
{
    auto bytes = testing::writeRecording(file("s.ronnyrec"), SessionHeader{},
                                         {{Direction::Received, 0, relay({1, 2, 3, 4, 5})},
                                          {Direction::Received, 1000, relay({6, 7, 8, 9, 10})}});
    bytes.resize(bytes.size() - 2);
    testing::writeBytes(file("cut.ronnyrec"), bytes);
    ronny::test::BackgroundProcess replay({kRonny, "replay", file("cut.ronnyrec"), "--pty", "--speed", "100"});
    const std::string path = replay.readLine(std::chrono::seconds(10));
    ASSERT_FALSE(path.empty());
    const int client = openClient(path);
    ASSERT_GE(client, 0);
    const auto expected = relay({1, 2, 3, 4, 5});
    EXPECT_EQ(readFromClient(client, expected.size() + 1, 2000), expected);
    EXPECT_EQ(replay.wait(std::chrono::seconds(10)), 0);
    ::close(client);
}

TEST_F(CliTest, ReplayOfHostileTimesNeitherStallsNorWaitsForEver)
{
    // A time of 2^64-1 us, then one going backwards: both play, the pause
    // before the first shortened to 60 s of session time (60 us at 10^6x).
    testing::writeRecording(file("times.ronnyrec"), SessionHeader{},
                            {{Direction::Received, 0, relay({1, 2, 3, 4, 5})},
                             {Direction::Received, UINT64_MAX, relay({6, 7, 8, 9, 10})},
                             {Direction::Received, 1000, relay({11, 12, 13, 14, 15})}});
    ronny::test::BackgroundProcess replay({kRonny, "replay", file("times.ronnyrec"), "--pty", "--speed", "1000000"});
    const std::string path = replay.readLine(std::chrono::seconds(10));
    ASSERT_FALSE(path.empty());
    const int client = openClient(path);
    ASSERT_GE(client, 0);
    std::vector<uint8_t> expected = relay({1, 2, 3, 4, 5});
    for (const auto &frame : {relay({6, 7, 8, 9, 10}), relay({11, 12, 13, 14, 15})})
        expected.insert(expected.end(), frame.begin(), frame.end());
    EXPECT_EQ(readFromClient(client, expected.size(), 5000), expected);
    EXPECT_EQ(replay.wait(std::chrono::seconds(10)), 0);
    ::close(client);
}

TEST_F(CliTest, ReplayRefusesUnreadableFilesAndBadArguments)
{
    testing::writeBytes(file("raw.bin"), relay({1, 2, 3, 4, 5}));
    const auto raw = runProcess({kRonny, "replay", file("raw.bin"), "--pty"});
    EXPECT_EQ(raw.exitStatus, 1);
    EXPECT_NE(raw.err.find("damaged at byte 0"), std::string::npos) << raw.err;
    EXPECT_TRUE(raw.out.empty());
    EXPECT_EQ(runProcess({kRonny, "replay", file("raw.bin")}).exitStatus, 2);
    EXPECT_EQ(runProcess({kRonny, "replay", file("raw.bin"), "--pty", "--speed", "0"}).exitStatus, 2);
    EXPECT_EQ(runProcess({kRonny, "replay", file("raw.bin"), "--pty", "--speed", "fast"}).exitStatus, 2);
}

} // namespace
} // namespace ronny::recording
