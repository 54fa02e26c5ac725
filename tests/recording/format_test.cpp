// The session file format: writer -> reader round trips, header fields,
// checksums and the magic.
#include <gtest/gtest.h>

#include <chrono>
#include <cstring>
#include <stdexcept>
#include <system_error>
#include <thread>

#include "recording/crc32.hpp"
#include "recording/format.hpp"
#include "recording/reader.hpp"
#include "recording/sniff.hpp"
#include "recording/wall_clock.hpp"
#include "recording/writer.hpp"
#include "tests/support/recording_files.hpp"

namespace ronny::recording {
namespace {

SessionHeader serialHeader()
{
    SessionHeader header;
    header.appVersion = "9.8.7";
    header.startUnixUs = *parseUtc("2025-03-01T14:05:09.250000Z");
    header.link = "serial";
    header.linkSettings = {{"port", "/dev/ttyUSB0"}, {"baud", "115200"}};
    return header;
}

TEST(Crc32, MatchesTheStandardCheckValue)
{
    const char *text = "123456789";
    EXPECT_EQ(crc32(reinterpret_cast<const uint8_t *>(text), 9), 0xCBF43926u);
    EXPECT_EQ(crc32(nullptr, 0), 0u);
}

TEST(WallClock, FormatsAndParsesUtcWithMicroseconds)
{
    EXPECT_EQ(formatUtc(0), "1970-01-01T00:00:00.000000Z");
    EXPECT_EQ(formatUtc(1740837909250001), "2025-03-01T14:05:09.250001Z");
    EXPECT_EQ(formatUtc(-1), "1969-12-31T23:59:59.999999Z");
    EXPECT_EQ(parseUtc("2025-03-01T14:05:09.250001Z"), 1740837909250001);
    EXPECT_EQ(parseUtc("2025-03-01T14:05:09Z"), 1740837909000000);
    EXPECT_EQ(parseUtc("2025-03-01T14:05:09.25Z"), 1740837909250000);
    EXPECT_FALSE(parseUtc("2025-03-01 14:05:09Z"));
    EXPECT_FALSE(parseUtc("2025-13-01T14:05:09Z"));
    EXPECT_FALSE(parseUtc("2025-03-01T14:05:09"));
    EXPECT_FALSE(parseUtc(""));
}

TEST(Format, RoundTripKeepsHeaderAndEveryRecord)
{
    const std::string dir = testing::scratchDirectory("roundtrip");
    const auto chunks = testing::smallSession();
    testing::writeRecording(dir + "/s.ronnyrec", serialHeader(), chunks);

    const Recording read = readRecordingFile(dir + "/s.ronnyrec");
    ASSERT_TRUE(read.readable());
    EXPECT_TRUE(read.damage.empty());
    EXPECT_EQ(read.header->formatVersion, format::kVersion);
    EXPECT_EQ(read.header->appVersion, "9.8.7");
    EXPECT_EQ(read.header->startUnixUs, serialHeader().startUnixUs);
    EXPECT_EQ(read.header->link, "serial");
    EXPECT_EQ(read.header->linkSettings, serialHeader().linkSettings);
    EXPECT_EQ(read.header->setting("baud"), "115200");
    EXPECT_FALSE(read.header->setting("parity"));
    ASSERT_EQ(read.records.size(), chunks.size());
    for (std::size_t i = 0; i < chunks.size(); ++i) {
        EXPECT_EQ(read.records[i].direction, chunks[i].direction) << i;
        EXPECT_EQ(read.records[i].timeUs, chunks[i].timeUs) << i;
        EXPECT_EQ(read.records[i].bytes, chunks[i].bytes) << i;
        EXPECT_FALSE(read.records[i].followsDamage);
    }
    EXPECT_EQ(read.durationUs(), chunks.back().timeUs);
}

TEST(Format, RecordOffsetsPointAtTheRecordsInTheFile)
{
    const std::string dir = testing::scratchDirectory("offsets");
    const auto bytes = testing::writeRecording(dir + "/s.ronnyrec", serialHeader(), testing::smallSession());
    const Recording read = parseRecording(bytes.data(), bytes.size());
    ASSERT_FALSE(read.records.empty());
    uint64_t expected = read.records.front().fileOffset;
    for (const Record &record : read.records) {
        EXPECT_EQ(record.fileOffset, expected);
        const uint8_t kind = record.direction == Direction::Received ? 'R' : 'T';
        EXPECT_EQ(bytes[record.fileOffset], kind);
        expected += format::kRecordOverhead + record.bytes.size();
    }
    EXPECT_EQ(expected, bytes.size());
}

TEST(Format, FileStartsWithMagicAndLittleEndianVersion)
{
    const std::string dir = testing::scratchDirectory("magic");
    const auto bytes = testing::writeRecording(dir + "/s.ronnyrec", serialHeader(), {});
    ASSERT_GE(bytes.size(), 10u);
    EXPECT_EQ(std::memcmp(bytes.data(), "RONNYREC", 8), 0);
    EXPECT_EQ(bytes[8], format::kVersion & 0xFF);
    EXPECT_EQ(bytes[9], format::kVersion >> 8);
    EXPECT_TRUE(isRecordingFile(dir + "/s.ronnyrec"));
    // An empty session is a valid recording without records.
    const Recording read = readRecordingFile(dir + "/s.ronnyrec");
    EXPECT_TRUE(read.readable());
    EXPECT_TRUE(read.records.empty());
    EXPECT_TRUE(read.damage.empty());
}

TEST(Format, HeaderTextIsReadableKeyValueLines)
{
    const std::string dir = testing::scratchDirectory("headertext");
    const auto bytes = testing::writeRecording(dir + "/s.ronnyrec", serialHeader(), {});
    const std::string text(bytes.begin(), bytes.end());
    EXPECT_NE(text.find("app_version=9.8.7\n"), std::string::npos);
    EXPECT_NE(text.find("start_time=2025-03-01T14:05:09.250000Z\n"), std::string::npos);
    EXPECT_NE(text.find("link=serial\nlink.port=/dev/ttyUSB0\nlink.baud=115200\n"), std::string::npos);
}

TEST(Format, WriterFillsVersionAndStartTimeWhenLeftEmpty)
{
    const std::string dir = testing::scratchDirectory("defaults");
    const int64_t before = wallClockNowUs();
    {
        Writer writer(dir + "/s.ronnyrec", SessionHeader{});
        EXPECT_EQ(writer.header().appVersion, buildVersion());
    }
    const Recording read = readRecordingFile(dir + "/s.ronnyrec");
    ASSERT_TRUE(read.readable());
    EXPECT_EQ(read.header->appVersion, buildVersion());
    EXPECT_GE(read.header->startUnixUs, before);
    EXPECT_LE(read.header->startUnixUs, wallClockNowUs());
}

TEST(Format, LongChunksBecomeSeveralRecordsWithTheSameTime)
{
    const std::string dir = testing::scratchDirectory("long");
    std::vector<uint8_t> chunk(format::kMaxRecordData * 2 + 5);
    for (std::size_t i = 0; i < chunk.size(); ++i)
        chunk[i] = static_cast<uint8_t>(i * 31);
    testing::writeRecording(dir + "/s.ronnyrec", serialHeader(), {{Direction::Received, 777, chunk}});
    const Recording read = readRecordingFile(dir + "/s.ronnyrec");
    ASSERT_EQ(read.records.size(), 3u);
    std::vector<uint8_t> joined;
    for (const Record &record : read.records) {
        EXPECT_EQ(record.timeUs, 777u);
        joined.insert(joined.end(), record.bytes.begin(), record.bytes.end());
    }
    EXPECT_EQ(joined, chunk);
}

TEST(Format, AppendStampsTheSessionClock)
{
    const std::string dir = testing::scratchDirectory("clock");
    const auto start = std::chrono::steady_clock::now();
    {
        Writer writer(dir + "/s.ronnyrec", serialHeader());
        std::this_thread::sleep_for(std::chrono::milliseconds(20));
        ASSERT_TRUE(writer.append(Direction::Received, std::vector<uint8_t>{0x31}));
        EXPECT_EQ(writer.sessionTimeUs(start - std::chrono::seconds(1)), 0u);
    }
    const auto elapsedUs = std::chrono::duration_cast<std::chrono::microseconds>(
                               std::chrono::steady_clock::now() - start).count();
    const Recording read = readRecordingFile(dir + "/s.ronnyrec");
    ASSERT_EQ(read.records.size(), 1u);
    EXPECT_GE(read.records[0].timeUs, 20000u);
    EXPECT_LE(read.records[0].timeUs, static_cast<uint64_t>(elapsedUs));
}

TEST(Format, CreateNewRefusesToOverwriteAndReplaceTruncates)
{
    const std::string dir = testing::scratchDirectory("modes");
    const std::string path = dir + "/s.ronnyrec";
    testing::writeRecording(path, serialHeader(), testing::smallSession());
    EXPECT_THROW(Writer(path, serialHeader(), Writer::Mode::CreateNew), std::system_error);
    { Writer replaced(path, serialHeader(), Writer::Mode::Replace); }
    EXPECT_TRUE(readRecordingFile(path).records.empty());
    EXPECT_THROW(Writer(dir + "/missing/dir/s.ronnyrec", serialHeader()), std::system_error);
}

TEST(Format, HeaderTextThatCannotBeStoredIsRejected)
{
    const std::string dir = testing::scratchDirectory("badheader");
    SessionHeader header = serialHeader();
    header.link = "serial\nlink.port=forged";
    EXPECT_THROW(Writer(dir + "/a.ronnyrec", header), std::invalid_argument);
    header = serialHeader();
    header.linkSettings = {{"a=b", "c"}};
    EXPECT_THROW(Writer(dir + "/b.ronnyrec", header), std::invalid_argument);
}

TEST(Format, AppendAfterCloseFailsWithAReason)
{
    const std::string dir = testing::scratchDirectory("closed");
    Writer writer(dir + "/s.ronnyrec", serialHeader());
    writer.close();
    EXPECT_FALSE(writer.append(Direction::Sent, std::vector<uint8_t>{0xC1}));
    EXPECT_FALSE(writer.error().empty());
}

TEST(Sniff, TellsRecordingsFromRawStreams)
{
    const uint8_t recording[] = {'R', 'O', 'N', 'N', 'Y', 'R', 'E', 'C', 1, 0};
    EXPECT_TRUE(looksLikeRecording(recording, sizeof recording));
    EXPECT_TRUE(looksLikeRecording(recording, 3)); // cut inside the magic
    const uint8_t raw[] = {0xB0, 0x00, 0x78, 0x00, 0x96};
    EXPECT_FALSE(looksLikeRecording(raw, sizeof raw));
    // One damaged byte of the magic still names a recording; two do not.
    const uint8_t flipped[] = {'R', 'O', 'N', 'N', 'Y', 'R', 'E', 'C' ^ 0x01};
    EXPECT_TRUE(looksLikeRecording(flipped, sizeof flipped));
    const uint8_t almost[] = {'R', 'O', 'N', 'N', 'Y', 'R', 'X', 'X'};
    EXPECT_FALSE(looksLikeRecording(almost, sizeof almost));
    EXPECT_FALSE(looksLikeRecording(raw, 0));
    EXPECT_FALSE(isRecordingFile("no/such/file"));
}

} // namespace
} // namespace ronny::recording
