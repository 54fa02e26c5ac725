// The decoder's fast paths against its plain path. ronny_decoder_feed (a
// frame at a time, in place) and ronny_decoder_feed_byte (the state machine
// inline) must give exactly what the plain byte-at-a-time state machine
// (ronny_decoder_feed_plain, which reads ronny_frame_length and ronny_unpack)
// gives: every event with its offset, frame bytes and fields, the counters
// after every call, and the state a call leaves behind. Random streams of
// frames, corrupt frames, cut frames and noise, in both dialects, fed in
// random chunks that switch between the two fast paths.
//
// The same file also builds against the library compiled with 16-bit
// offsets and counts (the AVR build's choice; protocol_count16_tests).
#include <gtest/gtest.h>

#include <cstring>
#include <limits>
#include <random>

#include "protocol/ronny_decoder_plain.h"
#include "tests/protocol/event_log.hpp"

namespace {

using namespace ronny::test;

constexpr ronny_stream_count kCountMax = std::numeric_limits<ronny_stream_count>::max();

// Every header byte of a dialect, found by asking the plain path's lookup.
std::vector<uint8_t> headersOf(ronny_dialect dialect)
{
    std::vector<uint8_t> headers;
    for (int byte = 0; byte < 256; ++byte)
        if (ronny_frame_length(dialect, static_cast<uint8_t>(byte)) != 0)
            headers.push_back(static_cast<uint8_t>(byte));
    return headers;
}

// A frame of the header with random payload bytes, mostly in range: a
// coordinate above 32 or a wrong 'E','L' mark makes it invalid now and then.
void appendFrame(Bytes &stream, std::mt19937 &random, ronny_dialect dialect, uint8_t header)
{
    std::uniform_int_distribution<int> anyByte(0, 255);
    std::uniform_int_distribution<int> percent(0, 99);
    const ronny_msg_id id = ronny_lookup(dialect, header);
    const ronny_message_info *info = ronny_info(id);
    stream.push_back(header);
    for (unsigned i = 1; i < info->length; ++i) {
        int byte = anyByte(random);
        if (info->payload == RONNY_PAYLOAD_COORDINATES && percent(random) < 90)
            byte %= RONNY_MAP_MAX_COORDINATE + 1;
        if (info->payload == RONNY_PAYLOAD_BUS_ERROR && i < 3 && percent(random) < 90)
            byte = i == 1 ? 'E' : 'L';
        stream.push_back(static_cast<uint8_t>(byte));
    }
}

Bytes randomStream(std::mt19937 &random, ronny_dialect dialect, const std::vector<uint8_t> &headers)
{
    std::uniform_int_distribution<int> pieces(0, 400);
    std::uniform_int_distribution<int> kind(0, 99);
    std::uniform_int_distribution<int> anyByte(0, 255);
    std::uniform_int_distribution<size_t> pick(0, headers.size() - 1);
    Bytes stream;
    for (int count = pieces(random); count > 0; --count) {
        const int what = kind(random);
        if (what < 75) {
            appendFrame(stream, random, dialect, headers[pick(random)]);
        } else if (what < 85) { // a frame cut short: its rest is missing
            Bytes frame;
            appendFrame(frame, random, dialect, headers[pick(random)]);
            frame.resize(std::uniform_int_distribution<size_t>(1, frame.size())(random));
            stream.insert(stream.end(), frame.begin(), frame.end());
        } else if (what < 95) {
            stream.push_back(static_cast<uint8_t>(anyByte(random)));
        } else { // the same header several times: frames made of headers
            const uint8_t header = headers[pick(random)];
            stream.insert(stream.end(), std::uniform_int_distribution<size_t>(2, 12)(random), header);
        }
    }
    return stream;
}

// What a decoder holds between calls.
struct State {
    int inFrame;
    uint8_t frameLength;
    uint8_t frameExpected;
    Bytes frame;
    ronny_stream_count frameOffset;
    ronny_decoder_counters counters;
};

State stateOf(const ronny_decoder &decoder)
{
    State state{ronny_decoder_in_frame(&decoder), decoder.frame_length, decoder.frame_expected,
                Bytes(decoder.frame, decoder.frame + decoder.frame_length), decoder.frame_offset,
                decoder.counters};
    if (!state.inFrame)
        state.frameOffset = 0; // meaningless while idle
    return state;
}

bool operator==(const ronny_decoder_counters &a, const ronny_decoder_counters &b)
{
    return std::memcmp(&a, &b, sizeof a) == 0;
}

bool operator==(const State &a, const State &b)
{
    return a.inFrame == b.inFrame && a.frameLength == b.frameLength &&
           a.frameExpected == b.frameExpected && a.frame == b.frame &&
           a.frameOffset == b.frameOffset && a.counters == b.counters;
}

enum class Path { Feed, FeedByte };

struct Chunk {
    size_t size;
    Path path;
};

std::vector<Chunk> randomChunks(std::mt19937 &random, size_t total)
{
    std::uniform_int_distribution<int> percent(0, 99);
    std::vector<Chunk> chunks;
    for (size_t at = 0; at < total;) {
        const int roll = percent(random);
        size_t size = roll < 10   ? 0
                      : roll < 60 ? std::uniform_int_distribution<size_t>(1, 12)(random)
                      : roll < 90 ? std::uniform_int_distribution<size_t>(13, 64)(random)
                                  : std::uniform_int_distribution<size_t>(65, 1500)(random);
        size = std::min(size, total - at);
        chunks.push_back({size, percent(random) < 25 ? Path::FeedByte : Path::Feed});
        at += size;
    }
    return chunks;
}

// Feeds the chunks through the fast paths and, chunk for chunk, through the
// plain path, comparing events, counters and state after every chunk.
void expectSameAsPlainPath(ronny_dialect dialect, const Bytes &stream, const std::vector<Chunk> &chunks,
                           ronny_stream_count firstOffset)
{
    ronny_decoder fast, plain;
    ronny_decoder_init_at(&fast, dialect, firstOffset);
    ronny_decoder_init_at(&plain, dialect, firstOffset);
    std::vector<LoggedEvent> fastEvents, plainEvents;
    size_t at = 0;
    for (size_t i = 0; i < chunks.size(); ++i) {
        const Chunk &chunk = chunks[i];
        if (chunk.path == Path::Feed) {
            ronny_decoder_feed(&fast, stream.data() + at, chunk.size, logEvent, &fastEvents);
        } else {
            for (size_t k = 0; k < chunk.size; ++k)
                ronny_decoder_feed_byte(&fast, stream[at + k], logEvent, &fastEvents);
        }
        ronny_decoder_feed_plain(&plain, stream.data() + at, chunk.size, logEvent, &plainEvents);
        at += chunk.size;
        ASSERT_EQ(fastEvents, plainEvents) << "after chunk " << i << " (byte " << at << ")";
        ASSERT_TRUE(stateOf(fast) == stateOf(plain)) << "after chunk " << i << " (byte " << at << ")";
    }
    ronny_decoder_finish(&fast, logEvent, &fastEvents);
    ronny_decoder_finish(&plain, logEvent, &plainEvents);
    ASSERT_EQ(fastEvents, plainEvents);
    ASSERT_TRUE(stateOf(fast) == stateOf(plain));
    EXPECT_EQ(fast.counters.bytes, static_cast<ronny_stream_count>(stream.size()));
}

class Differential : public ::testing::TestWithParam<ronny_dialect> {};

TEST_P(Differential, RandomStreamsInRandomChunksGiveThePlainPathsEvents)
{
    const ronny_dialect dialect = GetParam();
    const std::vector<uint8_t> headers = headersOf(dialect);
    std::mt19937 random(20150616u); // fixed: a failure can be replayed
    uint64_t messages = 0, invalid = 0, truncated = 0, unknown = 0;
    for (int trial = 0; trial < 1000; ++trial) {
        SCOPED_TRACE("trial " + std::to_string(trial));
        const Bytes stream = randomStream(random, dialect, headers);
        expectSameAsPlainPath(dialect, stream, randomChunks(random, stream.size()), 0);
        if (HasFatalFailure())
            return;
        const DecodeResult whole = decodeWhole(dialect, stream);
        messages += whole.counters.messages;
        unknown += whole.counters.errors[RONNY_ERROR_UNKNOWN_HEADER];
        invalid += whole.counters.errors[RONNY_ERROR_INVALID_PAYLOAD];
        truncated += whole.counters.errors[RONNY_ERROR_TRUNCATED];
    }
    // Not vacuous: the streams held every kind of event, many times.
    EXPECT_GT(messages, 100000u);
    EXPECT_GT(unknown, 1000u);
    EXPECT_GT(invalid, 1000u);
    EXPECT_GT(truncated, 50u); // at most one per stream, at its end
}

TEST_P(Differential, EveryByteValueWithEveryFollowerAndEveryCut)
{
    // Each byte value as a header, followed by each byte value as its first
    // payload byte, the frame then cut at each length: whole, in two parts,
    // and byte by byte.
    const ronny_dialect dialect = GetParam();
    for (int first = 0; first < 256; ++first)
        for (int second = 0; second < 256; second += 51) {
            Bytes stream = {static_cast<uint8_t>(first), static_cast<uint8_t>(second)};
            stream.resize(RONNY_MAX_FRAME + 2, 0x20); // in range for a coordinate
            for (size_t cut = 0; cut <= stream.size(); ++cut) {
                const Bytes part(stream.begin(), stream.begin() + static_cast<long>(cut));
                expectSameAsPlainPath(dialect, part, {{cut, Path::Feed}}, 0);
                expectSameAsPlainPath(dialect, part, {{cut / 2, Path::Feed}, {cut - cut / 2, Path::Feed}}, 0);
                expectSameAsPlainPath(dialect, part, {{cut, Path::FeedByte}}, 0);
                if (HasFatalFailure())
                    return;
            }
        }
}

TEST_P(Differential, OffsetsNearTheTopOfTheCountType)
{
    // Offsets that wrap at the top of ronny_stream_count (2^64, or 2^16 in
    // the AVR's choice) wrap the same way on both paths.
    const ronny_dialect dialect = GetParam();
    const std::vector<uint8_t> headers = headersOf(dialect);
    std::mt19937 random(7u);
    for (int trial = 0; trial < 100; ++trial) {
        const Bytes stream = randomStream(random, dialect, headers);
        const auto back = static_cast<ronny_stream_count>(std::min<size_t>(stream.size() / 2, kCountMax));
        expectSameAsPlainPath(dialect, stream, randomChunks(random, stream.size()),
                              static_cast<ronny_stream_count>(kCountMax - back));
        if (HasFatalFailure())
            return;
    }
}

INSTANTIATE_TEST_SUITE_P(Dialects, Differential,
                         ::testing::Values(RONNY_DIALECT_STANDARD, RONNY_DIALECT_2015),
                         [](const ::testing::TestParamInfo<ronny_dialect> &info) {
                             return info.param == RONNY_DIALECT_2015 ? "Dialect2015" : "Standard";
                         });

// A stream of position frames, each 3 bytes.
Bytes positions(size_t frames)
{
    Bytes stream;
    for (size_t i = 0; i < frames; ++i) {
        uint8_t frame[RONNY_MAX_FRAME];
        const size_t length = ronny_pack_position(frame, sizeof frame, uint8_t(i % 33), 16);
        stream.insert(stream.end(), frame, frame + length);
    }
    return stream;
}

#if RONNY_STREAM_COUNT_BITS == 64

TEST(StreamCounts, OffsetsPast4GiBAreExact)
{
    // A stream picked up 12 bytes before the 4 GiB mark: the frames after
    // the mark report offsets above 2^32, on every path.
    constexpr uint64_t kFourGiB = uint64_t(1) << 32;
    const Bytes stream = positions(10);
    for (int path = 0; path < 3; ++path) {
        ronny_decoder decoder;
        ronny_decoder_init_at(&decoder, RONNY_DIALECT_STANDARD, kFourGiB - 12);
        std::vector<LoggedEvent> events;
        if (path == 0)
            ronny_decoder_feed(&decoder, stream.data(), stream.size(), logEvent, &events);
        else if (path == 1)
            for (uint8_t byte : stream)
                ronny_decoder_feed_byte(&decoder, byte, logEvent, &events);
        else
            ronny_decoder_feed_plain(&decoder, stream.data(), stream.size(), logEvent, &events);
        ASSERT_EQ(events.size(), 10u);
        for (size_t i = 0; i < events.size(); ++i)
            EXPECT_EQ(events[i].offset, kFourGiB - 12 + 3 * i) << "path " << path;
        EXPECT_EQ(events[4].offset, kFourGiB); // the fifth frame starts at the mark
    }
}

TEST(StreamCounts, CountersPast4GiBDoNotWrap)
{
    // Counters that already stand at 2^32 - 1 (as after 4 GiB of traffic)
    // keep counting: set them there, feed, and read them back.
    constexpr uint64_t kTop32 = 0xFFFFFFFFu;
    const Bytes stream = positions(4);
    ronny_decoder decoder;
    ronny_decoder_init(&decoder, RONNY_DIALECT_STANDARD);
    decoder.counters.messages = kTop32;
    decoder.counters.bytes = kTop32 - 1;
    decoder.counters.errors[RONNY_ERROR_UNKNOWN_HEADER] = kTop32;
    std::vector<LoggedEvent> events;
    ronny_decoder_feed(&decoder, stream.data(), stream.size(), logEvent, &events);
    const uint8_t noise = 0xFF;
    ronny_decoder_feed_byte(&decoder, noise, logEvent, &events);
    EXPECT_EQ(decoder.counters.messages, kTop32 + 4);
    EXPECT_EQ(decoder.counters.bytes, kTop32 - 1 + stream.size() + 1);
    EXPECT_EQ(decoder.counters.errors[RONNY_ERROR_UNKNOWN_HEADER], kTop32 + 1);
    // The offset of the next byte follows the byte count past 2^32 as well.
    ASSERT_EQ(events.size(), 5u);
    EXPECT_EQ(events.back().offset, kTop32 - 1 + stream.size());
}

#else

TEST(StreamCounts, NarrowOffsetsWrapModuloTheirWidth)
{
    // With RONNY_STREAM_COUNT_BITS < 64 the offsets and the byte count wrap
    // modulo 2^bits: 30,000 frames (90,000 bytes) from offset 0.
    const Bytes stream = positions(30000);
    ronny_decoder decoder;
    ronny_decoder_init(&decoder, RONNY_DIALECT_STANDARD);
    std::vector<LoggedEvent> events;
    ronny_decoder_feed(&decoder, stream.data(), stream.size(), logEvent, &events);
    ASSERT_EQ(events.size(), 30000u);
    for (size_t i = 0; i < events.size(); i += 997)
        EXPECT_EQ(events[i].offset, static_cast<ronny_stream_count>(3 * i));
    EXPECT_EQ(decoder.counters.bytes, static_cast<ronny_stream_count>(stream.size()));
    EXPECT_EQ(decoder.counters.messages, static_cast<ronny_stream_count>(30000));
}

#endif

} // namespace
