// Resynchronising after damage: a damaged stretch in which every offset looks
// like the start of a record (kind 'R', a valid data length) must be crossed
// by trying each offset once, and the records after it must all be found,
// whatever size the pieces are fed in. Also the running CRC the search uses.
#include <gtest/gtest.h>

#include <random>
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

// A header, `garbage` bytes of "R\x00\x10" repeated (each a candidate record
// of 4096 data bytes whose checksum fails), then `after` intact records.
std::vector<uint8_t> worstCaseDamage(std::size_t garbage, int after)
{
    std::vector<uint8_t> bytes = testing::writeRecording(
        testing::scratchDirectory("worst-case") + "/w.ronnyrec", SessionHeader{}, {});
    static const uint8_t pattern[] = {'R', 0x00, 0x10};
    for (std::size_t i = 0; i < garbage; ++i)
        bytes.push_back(pattern[i % sizeof pattern]);
    for (int i = 0; i < after; ++i) {
        const uint8_t data[] = {0x30, static_cast<uint8_t>(i), 0x07};
        encodeRecord(bytes, Direction::Received, 1000u * static_cast<uint64_t>(i), data, sizeof data);
    }
    return bytes;
}

Recording parseInPieces(const std::vector<uint8_t> &bytes, std::size_t piece)
{
    RecordingParser parser;
    Recording result;
    for (std::size_t at = 0; at < bytes.size(); at += piece) {
        parser.feed(bytes.data() + at, std::min(piece, bytes.size() - at));
        for (Record &record : parser.takeRecords())
            result.records.push_back(std::move(record));
    }
    parser.finish();
    for (Record &record : parser.takeRecords())
        result.records.push_back(std::move(record));
    result.header = parser.header();
    result.damage = parser.damage();
    return result;
}

TEST(Resync, CrossesAStretchWhereEveryOffsetLooksLikeARecord)
{
    const std::size_t garbage = 60000;
    const std::vector<uint8_t> bytes = worstCaseDamage(garbage, 5);
    for (std::size_t piece : {std::size_t{1} << 16, std::size_t{4096}, std::size_t{1000}, bytes.size()}) {
        SCOPED_TRACE("piece " + std::to_string(piece));
        const Recording read = parseInPieces(bytes, piece);
        ASSERT_TRUE(read.header.has_value());
        ASSERT_EQ(read.damage.size(), 1u);
        EXPECT_EQ(read.damage[0].length, garbage);
        ASSERT_EQ(read.records.size(), 5u);
        EXPECT_TRUE(read.records[0].followsDamage);
        EXPECT_EQ(read.records[4].bytes[1], 4);
    }
}

TEST(Resync, DamageRunningToTheEndIsOneStretch)
{
    const std::vector<uint8_t> bytes = worstCaseDamage(20000, 0);
    const Recording read = parseInPieces(bytes, 777);
    ASSERT_EQ(read.damage.size(), 1u);
    EXPECT_EQ(read.damage[0].offset + read.damage[0].length, bytes.size());
    EXPECT_TRUE(read.records.empty());
}

TEST(Resync, ManyDamagedStretchesAreCountedBeyondTheOnesKept)
{
    std::vector<uint8_t> bytes = worstCaseDamage(0, 0);
    const std::size_t stretches = RecordingParser::kMaxDamageKept + 50;
    for (std::size_t i = 0; i < stretches; ++i) {
        bytes.push_back(0xEE);
        const uint8_t data[] = {0x30, 0x01, 0x02};
        encodeRecord(bytes, Direction::Sent, i, data, sizeof data);
    }
    RecordingParser parser;
    parser.feed(bytes.data(), bytes.size());
    parser.finish();
    EXPECT_EQ(parser.damage().size(), RecordingParser::kMaxDamageKept);
    EXPECT_EQ(parser.damageCount(), stretches);
    EXPECT_EQ(parser.takeRecords().size(), stretches);
}

TEST(RunningCrc, AnyStretchHasTheCrcOfItsBytes)
{
    std::mt19937 random(7);
    std::vector<uint8_t> bytes(20000);
    for (uint8_t &byte : bytes)
        byte = static_cast<uint8_t>(random());
    RunningCrc running;
    running.append(bytes.data(), 12000);
    running.dropFront(3000);
    running.append(bytes.data() + 12000, bytes.size() - 12000);
    for (int trial = 0; trial < 2000; ++trial) {
        const std::size_t from = 3000 + random() % 16000;
        const std::size_t length = std::min<std::size_t>(random() % RunningCrc::kMaxSpan, bytes.size() - from);
        ASSERT_EQ(running.crcOf(from - 3000, from - 3000 + length), crc32(bytes.data() + from, length))
            << "from " << from << " length " << length;
    }
}

} // namespace
} // namespace ronny::recording
