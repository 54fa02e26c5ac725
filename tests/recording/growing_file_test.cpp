// Reading a session file while it is still being written (the station's
// current session, a replay of a live file).
#include <gtest/gtest.h>

#include <fstream>

#include "recording/reader.hpp"
#include "recording/record_encoding.hpp"
#include "recording/writer.hpp"
#include "tests/support/recording_files.hpp"

namespace ronny::recording {
namespace {

void appendRaw(const std::string &path, const uint8_t *data, std::size_t length)
{
    std::ofstream file(path, std::ios::binary | std::ios::app);
    file.write(reinterpret_cast<const char *>(data), static_cast<std::streamsize>(length));
}

TEST(GrowingFile, PollPicksUpRecordsAsTheyAreWritten)
{
    const std::string path = testing::scratchDirectory("growing") + "/live.ronnyrec";
    Writer writer(path, SessionHeader{});
    FileReader reader(path);
    EXPECT_TRUE(reader.poll().empty());
    ASSERT_TRUE(reader.header());

    ASSERT_TRUE(writer.appendAt(Direction::Received, 10, std::vector<uint8_t>{0x31}.data(), 1));
    auto first = reader.poll();
    ASSERT_EQ(first.size(), 1u);
    EXPECT_EQ(first[0].timeUs, 10u);

    const std::vector<uint8_t> drive = {0xC1};
    ASSERT_TRUE(writer.appendAt(Direction::Sent, 20, drive.data(), drive.size()));
    ASSERT_TRUE(writer.appendAt(Direction::Sent, 30, drive.data(), drive.size()));
    auto next = reader.poll();
    ASSERT_EQ(next.size(), 2u);
    EXPECT_EQ(next[1].timeUs, 30u);
    EXPECT_TRUE(reader.damage().empty());
    EXPECT_EQ(reader.bytesPending(), 0u);
}

TEST(GrowingFile, AHalfWrittenRecordWaitsUntilItIsComplete)
{
    const std::string path = testing::scratchDirectory("halfwritten") + "/live.ronnyrec";
    { Writer writer(path, SessionHeader{}); }
    FileReader reader(path);
    reader.poll();

    std::vector<uint8_t> record;
    const std::vector<uint8_t> data = {0x30, 16, 17};
    encodeRecord(record, Direction::Received, 500, data.data(), data.size());
    const std::size_t half = record.size() / 2;
    appendRaw(path, record.data(), half);
    EXPECT_TRUE(reader.poll().empty());
    EXPECT_EQ(reader.bytesPending(), half);
    EXPECT_TRUE(reader.damage().empty()); // not damage: the writer may still finish it

    appendRaw(path, record.data() + half, record.size() - half);
    auto records = reader.poll();
    ASSERT_EQ(records.size(), 1u);
    EXPECT_EQ(records[0].bytes, data);
    EXPECT_EQ(reader.bytesPending(), 0u);
}

TEST(GrowingFile, FinishTurnsAnIncompleteTailIntoDamage)
{
    const std::string path = testing::scratchDirectory("finishtail") + "/live.ronnyrec";
    { Writer writer(path, SessionHeader{}); }
    FileReader reader(path);
    reader.poll();
    const uint64_t tailAt = reader.bytesRead();
    std::vector<uint8_t> record;
    const uint8_t data[] = {0x31};
    encodeRecord(record, Direction::Received, 1, data, 1);
    appendRaw(path, record.data(), record.size() - 1);
    EXPECT_TRUE(reader.finish().empty());
    ASSERT_EQ(reader.damage().size(), 1u);
    EXPECT_EQ(reader.damage()[0].offset, tailAt);
    EXPECT_EQ(reader.damage()[0].length, record.size() - 1);
}

TEST(GrowingFile, AHeaderStillBeingWrittenIsNotYetAFailure)
{
    const std::string source = testing::scratchDirectory("growingheader");
    const auto bytes = testing::writeRecording(source + "/whole.ronnyrec", SessionHeader{},
                                               testing::smallSession());
    const std::string path = source + "/live.ronnyrec";
    testing::writeBytes(path, std::vector<uint8_t>(bytes.begin(), bytes.begin() + 12));
    FileReader reader(path);
    EXPECT_TRUE(reader.poll().empty());
    EXPECT_FALSE(reader.header());
    EXPECT_FALSE(reader.failed());
    appendRaw(path, bytes.data() + 12, bytes.size() - 12);
    EXPECT_EQ(reader.poll().size(), testing::smallSession().size());
    EXPECT_TRUE(reader.header());
}

TEST(GrowingFile, AMagicWithOneDamagedByteIsReadAsTheWholeFileIsByteByByte)
{
    // Found by the session_files fuzz target: written one byte at a time, a
    // file whose first byte is damaged was "not a Ronny recording" on its
    // first byte, while the whole file reads as a recording with that damage.
    const std::string source = testing::scratchDirectory("growingmagic");
    auto bytes = testing::writeRecording(source + "/whole.ronnyrec", SessionHeader{}, testing::smallSession());
    bytes[0] = 0x00;
    const Recording whole = parseRecording(bytes.data(), bytes.size());
    ASSERT_TRUE(whole.header);
    ASSERT_EQ(whole.records.size(), testing::smallSession().size());

    const std::string path = source + "/live.ronnyrec";
    testing::writeBytes(path, {});
    FileReader reader(path);
    std::size_t found = 0;
    for (uint8_t byte : bytes) {
        appendRaw(path, &byte, 1);
        found += reader.poll().size();
        EXPECT_FALSE(reader.failed());
    }
    found += reader.finish().size();
    EXPECT_EQ(found, whole.records.size());
    ASSERT_EQ(reader.damage().size(), whole.damage.size());
    EXPECT_EQ(reader.damage()[0].reason, whole.damage[0].reason);
}

TEST(GrowingFile, AFileThatIsNoRecordingFailsOnceItsMagicIsWhole)
{
    const std::string path = testing::scratchDirectory("growingforeign") + "/notes.ronnyrec";
    testing::writeBytes(path, {});
    FileReader reader(path);
    const std::string text = "plain text, not a recording";
    for (std::size_t i = 0; i < text.size(); ++i) {
        appendRaw(path, reinterpret_cast<const uint8_t *>(text.data()) + i, 1);
        reader.poll();
        EXPECT_EQ(reader.failed(), i + 1 >= 8) << "after " << i + 1 << " bytes";
    }
}

TEST(GrowingFile, AMissingFileThrows)
{
    EXPECT_THROW(FileReader("no/such/recording.ronnyrec"), std::system_error);
    EXPECT_THROW(readRecordingFile("no/such/recording.ronnyrec"), std::system_error);
}

} // namespace
} // namespace ronny::recording
