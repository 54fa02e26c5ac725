// Splitting a stream at any byte boundary must not change the events: two
// chunks at every split point, byte by byte, and random chunkings.
#include <gtest/gtest.h>

#include <random>

#include "protocol/ronny_message.hpp"
#include "tests/protocol/event_log.hpp"
#include "tests/protocol/sample_streams.hpp"

namespace {

using namespace ronny::test;

class Split : public ::testing::TestWithParam<ronny_dialect> {
protected:
    Bytes stream() const { return mixedStream(GetParam()); }
};

// Guards against a vacuous pass: the reference run contains every kind.
TEST_P(Split, ReferenceStreamHasMessagesAndEveryErrorKind)
{
    const DecodeResult reference = decodeWhole(GetParam(), stream());
    EXPECT_GT(reference.counters.messages, 20u);
    EXPECT_EQ(reference.counters.errors[RONNY_ERROR_UNKNOWN_HEADER], 1u);
    EXPECT_EQ(reference.counters.errors[RONNY_ERROR_INVALID_PAYLOAD], 1u);
    EXPECT_EQ(reference.counters.errors[RONNY_ERROR_TRUNCATED], 1u);
}

TEST_P(Split, TwoChunksAtEverySplitPoint)
{
    const Bytes bytes = stream();
    const DecodeResult reference = decodeWhole(GetParam(), bytes);
    for (size_t split = 0; split <= bytes.size(); ++split) {
        SCOPED_TRACE("split at " + std::to_string(split));
        const DecodeResult result = decodeInChunks(GetParam(), bytes, {split});
        ASSERT_EQ(result.events, reference.events);
        EXPECT_EQ(result.counters.messages, reference.counters.messages);
        EXPECT_EQ(result.counters.bytes, bytes.size());
    }
}

TEST_P(Split, ByteByByte)
{
    const Bytes bytes = stream();
    const DecodeResult reference = decodeWhole(GetParam(), bytes);
    const DecodeResult result = decodeByteByByte(GetParam(), bytes);
    EXPECT_EQ(result.events, reference.events);
    EXPECT_EQ(result.counters.bytes, reference.counters.bytes);
}

TEST_P(Split, RandomChunkings)
{
    const Bytes bytes = stream();
    const DecodeResult reference = decodeWhole(GetParam(), bytes);
    std::mt19937 random(20150101u); // fixed seed: a failure can be replayed
    std::uniform_int_distribution<size_t> chunkSize(0, 13);
    for (int trial = 0; trial < 300; ++trial) {
        std::vector<size_t> chunks;
        for (size_t total = 0; total < bytes.size();) {
            chunks.push_back(chunkSize(random));
            total += chunks.back();
        }
        SCOPED_TRACE("trial " + std::to_string(trial));
        ASSERT_EQ(decodeInChunks(GetParam(), bytes, chunks).events, reference.events);
    }
}

// Three chunks around a frame that is replayed after an invalid payload.
TEST_P(Split, EveryPairOfSplitPointsInTheGoldenStream)
{
    Bytes bytes = goldenStream(GetParam());
    bytes.insert(bytes.begin() + 6, {RONNY_HDR_MAPPED_SQUARE, RONNY_HDR_SENSOR_RELAY, 1});
    const DecodeResult reference = decodeWhole(GetParam(), bytes);
    ASSERT_GE(reference.counters.errors[RONNY_ERROR_INVALID_PAYLOAD], 1u);
    for (size_t first = 0; first <= 24; ++first)
        for (size_t second = 0; second <= 24; ++second) {
            SCOPED_TRACE(std::to_string(first) + "+" + std::to_string(second));
            ASSERT_EQ(decodeInChunks(GetParam(), bytes, {first, second}).events, reference.events);
        }
}

// The C++ Decoder gives the same events at every split point.
TEST_P(Split, CppDecoderAtEverySplitPoint)
{
    const Bytes bytes = stream();
    const DecodeResult reference = decodeWhole(GetParam(), bytes);
    for (size_t split = 0; split <= bytes.size(); ++split) {
        ronny::Decoder decoder(GetParam());
        std::vector<ronny::Event> events;
        decoder.feed(bytes.data(), split, events);
        decoder.feed(bytes.data() + split, bytes.size() - split, events);
        decoder.finish(events);
        ASSERT_EQ(events.size(), reference.events.size()) << "split at " << split;
        EXPECT_EQ(decoder.counters().messages, reference.counters.messages);
        EXPECT_EQ(decoder.counters().bytes, bytes.size());
        EXPECT_EQ(decoder.dialect(), GetParam());
        for (size_t i = 0; i < events.size(); ++i) {
            const LoggedEvent &expected = reference.events[i];
            SCOPED_TRACE("split at " + std::to_string(split) + ", event " + std::to_string(i));
            EXPECT_EQ(events[i].isError, expected.kind == RONNY_EVENT_ERROR);
            EXPECT_EQ(events[i].offset, expected.offset);
            EXPECT_EQ(events[i].header, expected.header);
            EXPECT_EQ(events[i].frame, expected.frame);
            if (events[i].isError) {
                EXPECT_EQ(int(events[i].error), expected.error);
            } else {
                EXPECT_TRUE(messagesEqual(ronny::toC(events[i].message), expected.message));
            }
        }
    }
}

INSTANTIATE_TEST_SUITE_P(Dialects, Split,
                         ::testing::Values(RONNY_DIALECT_STANDARD, RONNY_DIALECT_2015),
                         [](const ::testing::TestParamInfo<ronny_dialect> &info) {
                             return info.param == RONNY_DIALECT_2015 ? std::string("Dialect2015")
                                                                     : std::string("Standard");
                         });

} // namespace
