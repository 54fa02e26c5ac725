// Damaged files: cut short at every byte, a byte changed anywhere, garbage
// in between, wrong files. The reader returns every intact record, reports
// each damaged stretch with its offset, and never crashes.
#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

#include "recording/crc32.hpp"
#include "recording/format.hpp"
#include "recording/parser.hpp"
#include "recording/reader.hpp"
#include "recording/record_encoding.hpp"
#include "tests/support/recording_files.hpp"

namespace ronny::recording {
namespace {

struct Layout {
    std::vector<uint8_t> bytes;
    std::size_t headerSize = 0; // both header blocks
    std::size_t blockSize = 0;  // one header block
    std::vector<std::size_t> recordStarts; // plus the file size at the end
};

// A small recording and where its header and records end.
Layout smallRecording(const std::string &testName)
{
    SessionHeader header;
    header.startUnixUs = 1740837909000000;
    header.link = "simulator";
    header.linkSettings = {{"maze", "resources/mazes/competition.txt"}};
    Layout layout;
    layout.bytes = testing::writeRecording(testing::scratchDirectory(testName) + "/s.ronnyrec",
                                           header, testing::smallSession());
    const Recording read = parseRecording(layout.bytes.data(), layout.bytes.size());
    layout.headerSize = read.records.front().fileOffset;
    layout.blockSize = layout.headerSize / 2;
    for (const Record &record : read.records)
        layout.recordStarts.push_back(record.fileOffset);
    layout.recordStarts.push_back(layout.bytes.size());
    return layout;
}

Recording parsePrefix(const std::vector<uint8_t> &bytes, std::size_t length)
{
    return parseRecording(bytes.data(), length);
}

TEST(Truncation, EveryCutOpensAndReportsTheDamageOffset)
{
    const Layout layout = smallRecording("cut");
    const Recording whole = parseRecording(layout.bytes.data(), layout.bytes.size());
    for (std::size_t cut = 0; cut <= layout.bytes.size(); ++cut) {
        SCOPED_TRACE("cut at byte " + std::to_string(cut));
        const Recording read = parsePrefix(layout.bytes, cut);
        if (cut < layout.blockSize) {
            EXPECT_FALSE(read.readable());
            ASSERT_EQ(read.damage.size(), 1u);
            EXPECT_EQ(read.damage[0].offset, 0u);
            EXPECT_EQ(read.damage[0].length, cut);
            EXPECT_TRUE(read.records.empty());
            continue;
        }
        if (cut < layout.headerSize) {
            // The first block is whole: readable, the copy reported cut.
            EXPECT_TRUE(read.readable());
            if (cut == layout.blockSize) {
                EXPECT_TRUE(read.damage.empty());
                continue;
            }
            ASSERT_EQ(read.damage.size(), 1u);
            EXPECT_EQ(read.damage[0].offset, layout.blockSize);
            EXPECT_EQ(read.damage[0].offset + read.damage[0].length, cut);
            EXPECT_TRUE(read.records.empty());
            continue;
        }
        ASSERT_TRUE(read.readable());
        // The records that end at or before the cut, exactly as in the whole file.
        std::size_t complete = 0;
        while (complete + 1 < layout.recordStarts.size() && layout.recordStarts[complete + 1] <= cut)
            ++complete;
        ASSERT_EQ(read.records.size(), complete);
        for (std::size_t i = 0; i < complete; ++i)
            EXPECT_EQ(read.records[i].bytes, whole.records[i].bytes);
        const std::size_t cutRecordStart = layout.recordStarts[complete];
        if (cut == cutRecordStart) {
            EXPECT_TRUE(read.damage.empty()); // cut between records: nothing is lost
        } else {
            ASSERT_EQ(read.damage.size(), 1u);
            EXPECT_EQ(read.damage[0].offset, cutRecordStart);
            EXPECT_EQ(read.damage[0].length, cut - cutRecordStart);
            EXPECT_NE(read.damage[0].reason.find("file ends inside a record"), std::string::npos);
        }
    }
}

TEST(Truncation, CutInsideTheHeaderSaysSo)
{
    const Layout layout = smallRecording("cutheader");
    const Recording read = parsePrefix(layout.bytes, 20);
    ASSERT_EQ(read.damage.size(), 1u);
    EXPECT_EQ(read.damage[0].reason, "file ends inside the header");
    EXPECT_EQ(describe(read.damage[0]),
              "damaged at byte 0 (20 bytes skipped): file ends inside the header");
    EXPECT_EQ(parsePrefix(layout.bytes, 0).damage.at(0).reason, "file is empty");
}

TEST(Damage, AChangedByteLosesOnlyItsRecord)
{
    const Layout layout = smallRecording("flip");
    const Recording whole = parseRecording(layout.bytes.data(), layout.bytes.size());
    for (std::size_t at = layout.headerSize; at < layout.bytes.size(); ++at) {
        SCOPED_TRACE("byte " + std::to_string(at) + " changed");
        std::vector<uint8_t> damaged = layout.bytes;
        damaged[at] ^= 0x5A;
        const Recording read = parseRecording(damaged.data(), damaged.size());
        std::size_t hit = 0;
        while (layout.recordStarts[hit + 1] <= at)
            ++hit;
        ASSERT_EQ(read.damage.size(), 1u);
        EXPECT_EQ(read.damage[0].offset, layout.recordStarts[hit]);
        EXPECT_EQ(read.damage[0].length, layout.recordStarts[hit + 1] - layout.recordStarts[hit]);
        ASSERT_EQ(read.records.size(), whole.records.size() - 1);
        for (std::size_t i = 0, j = 0; i < whole.records.size(); ++i) {
            if (i == hit)
                continue;
            EXPECT_EQ(read.records[j].bytes, whole.records[i].bytes);
            EXPECT_EQ(read.records[j].followsDamage, i == hit + 1);
            ++j;
        }
    }
}

TEST(Damage, AChangedHeaderByteLosesNoRecordAndIsReported)
{
    const Layout layout = smallRecording("flipheader");
    const Recording whole = parseRecording(layout.bytes.data(), layout.bytes.size());
    for (std::size_t at = 0; at < layout.headerSize; ++at) {
        for (uint8_t bit : {0x01, 0x80}) {
            SCOPED_TRACE("header byte " + std::to_string(at) + " changed by " + std::to_string(bit));
            std::vector<uint8_t> damaged = layout.bytes;
            damaged[at] ^= bit;
            const Recording read = parseRecording(damaged.data(), damaged.size());
            ASSERT_TRUE(read.readable());
            EXPECT_EQ(read.header->link, whole.header->link);
            EXPECT_EQ(read.header->linkSettings, whole.header->linkSettings);
            ASSERT_EQ(read.records.size(), whole.records.size());
            EXPECT_EQ(read.records.back().bytes, whole.records.back().bytes);
            ASSERT_EQ(read.damage.size(), 1u);
            EXPECT_LE(read.damage[0].offset, at);
            EXPECT_GT(read.damage[0].offset + read.damage[0].length, at);
        }
    }
}

// The small recording with the start_time in both header blocks replaced by
// `value` (as long as the time), the checksums made good: only the value is wrong.
std::vector<uint8_t> withStartTime(const Layout &layout, const std::string &value)
{
    std::vector<uint8_t> bytes = layout.bytes;
    const std::string key = "start_time=";
    for (std::size_t block = 0; block < layout.headerSize; block += layout.blockSize) {
        const auto from = bytes.begin() + static_cast<std::ptrdiff_t>(block);
        const auto found = std::search(from, from + static_cast<std::ptrdiff_t>(layout.blockSize), key.begin(), key.end());
        const auto valueAt = found + static_cast<std::ptrdiff_t>(key.size());
        EXPECT_EQ(std::find(valueAt, bytes.end(), '\n') - valueAt, static_cast<std::ptrdiff_t>(value.size()));
        std::copy(value.begin(), value.end(), valueAt);
        const std::size_t crcAt = block + layout.blockSize - format::kCrcSize;
        const uint32_t crc = crc32(bytes.data() + block + format::kMagicSize, crcAt - block - format::kMagicSize);
        for (std::size_t i = 0; i < format::kCrcSize; ++i)
            bytes[crcAt + i] = static_cast<uint8_t>(crc >> (8 * i));
    }
    return bytes;
}

TEST(Damage, AStartTimeThatIsNoTimeLeavesEveryRecordReadable)
{
    const Layout layout = smallRecording("starttime");
    const Recording whole = parseRecording(layout.bytes.data(), layout.bytes.size());
    const std::vector<uint8_t> bytes = withStartTime(layout, "2025-13-99T99:99:99.\x01" "00000Z");
    const Recording read = parseRecording(bytes.data(), bytes.size());
    ASSERT_TRUE(read.readable());
    EXPECT_EQ(read.header->startUnixUs, 0) << "unknown";
    EXPECT_EQ(read.header->link, whole.header->link);
    EXPECT_EQ(read.header->linkSettings, whole.header->linkSettings);
    ASSERT_EQ(read.records.size(), whole.records.size());
    for (std::size_t i = 0; i < read.records.size(); ++i) {
        EXPECT_EQ(read.records[i].bytes, whole.records[i].bytes);
        EXPECT_FALSE(read.records[i].followsDamage);
    }
    // Said once, as damage of no bytes at the value's line, control bytes escaped.
    ASSERT_EQ(read.damage.size(), 1u);
    EXPECT_EQ(read.damage[0].length, 0u);
    EXPECT_LT(read.damage[0].offset, layout.blockSize);
    EXPECT_EQ(read.damage[0].reason, "the header's start_time \"2025-13-99T99:99:99.\\x0100000Z\" is not a time like "
                                     "2026-05-17T09:30:00Z (the session's start is unknown)");
}

TEST(Damage, Version1FilesStillReadAndAChangedHeaderByteMakesThemUnreadable)
{
    SessionHeader header;
    header.link = "simulator";
    std::vector<uint8_t> bytes = encodeHeader(header, 1);
    const std::size_t headerSize = bytes.size();
    const uint8_t data[] = {0x30, 0x03, 0x1d};
    encodeRecord(bytes, Direction::Received, 5000, data, sizeof data);
    const Recording read = parseRecording(bytes.data(), bytes.size());
    ASSERT_TRUE(read.readable());
    EXPECT_EQ(read.header->formatVersion, 1);
    EXPECT_EQ(read.header->link, "simulator");
    ASSERT_EQ(read.records.size(), 1u);
    EXPECT_EQ(read.records[0].timeUs, 5000u);
    EXPECT_TRUE(read.damage.empty());
    for (std::size_t at = format::kMagicSize; at < headerSize; ++at) {
        SCOPED_TRACE("header byte " + std::to_string(at) + " changed");
        std::vector<uint8_t> damaged = bytes;
        damaged[at] ^= 0x01;
        const Recording broken = parseRecording(damaged.data(), damaged.size());
        EXPECT_FALSE(broken.readable());
        ASSERT_EQ(broken.damage.size(), 1u);
        EXPECT_EQ(broken.damage[0].offset + broken.damage[0].length, damaged.size());
    }
}

TEST(Damage, GarbageBetweenRecordsIsSkippedAndReported)
{
    const Layout layout = smallRecording("garbage");
    std::vector<uint8_t> damaged = layout.bytes;
    const std::size_t at = layout.recordStarts[2];
    const std::vector<uint8_t> garbage = {'R', 0xFF, 0x00, 'T', 0x01, 0x00, 0x42};
    damaged.insert(damaged.begin() + static_cast<long>(at), garbage.begin(), garbage.end());
    const Recording read = parseRecording(damaged.data(), damaged.size());
    ASSERT_EQ(read.damage.size(), 1u);
    EXPECT_EQ(read.damage[0].offset, at);
    EXPECT_EQ(read.damage[0].length, garbage.size());
    EXPECT_EQ(read.records.size(), layout.recordStarts.size() - 1);
    EXPECT_TRUE(read.records[2].followsDamage);
}

TEST(Damage, ARawByteStreamIsNotARecording)
{
    const std::vector<uint8_t> raw = {0xB0, 0, 120, 0, 150, 1, 44, 0, 200, 3, 82};
    const Recording read = parseRecording(raw.data(), raw.size());
    EXPECT_FALSE(read.readable());
    ASSERT_EQ(read.damage.size(), 1u);
    EXPECT_EQ(read.damage[0].offset, 0u);
    EXPECT_EQ(read.damage[0].length, raw.size());
    EXPECT_NE(read.damage[0].reason.find("not a Ronny recording"), std::string::npos);
}

TEST(Damage, ANewerFormatVersionIsRefusedAtItsOffset)
{
    // A later writer's header, intact: its checksum holds, its version is new.
    std::vector<uint8_t> bytes = encodeHeader(SessionHeader{}, format::kVersion + 1);
    const Recording read = parseRecording(bytes.data(), bytes.size());
    EXPECT_FALSE(read.readable());
    ASSERT_EQ(read.damage.size(), 1u);
    EXPECT_EQ(read.damage[0].offset, format::kMagicSize);
    EXPECT_NE(read.damage[0].reason.find("format version " + std::to_string(format::kVersion + 1) + " is not supported"),
              std::string::npos) << read.damage[0].reason;
}

TEST(Parser, AnySplitGivesTheSameResultAsTheWholeFile)
{
    const Layout layout = smallRecording("split");
    std::vector<uint8_t> damaged = layout.bytes;
    damaged[layout.recordStarts[3] + 5] ^= 0xFF; // one damaged record in the middle
    damaged.resize(damaged.size() - 3);          // and a cut last record
    const Recording whole = parseRecording(damaged.data(), damaged.size());
    for (std::size_t split = 0; split <= damaged.size(); ++split) {
        SCOPED_TRACE("split at " + std::to_string(split));
        RecordingParser parser;
        parser.feed(damaged.data(), split);
        auto records = parser.takeRecords();
        parser.feed(damaged.data() + split, damaged.size() - split);
        parser.finish();
        for (Record &record : parser.takeRecords())
            records.push_back(std::move(record));
        ASSERT_EQ(records.size(), whole.records.size());
        for (std::size_t i = 0; i < records.size(); ++i) {
            EXPECT_EQ(records[i].fileOffset, whole.records[i].fileOffset);
            EXPECT_EQ(records[i].followsDamage, whole.records[i].followsDamage);
        }
        ASSERT_EQ(parser.damage().size(), whole.damage.size());
        for (std::size_t i = 0; i < whole.damage.size(); ++i) {
            EXPECT_EQ(parser.damage()[i].offset, whole.damage[i].offset);
            EXPECT_EQ(parser.damage()[i].length, whole.damage[i].length);
        }
    }
}

} // namespace
} // namespace ronny::recording
