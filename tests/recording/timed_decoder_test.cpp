// Decoding a recording: times from the record that holds a frame's header,
// separate streams per direction, and no frame across damage.
#include <gtest/gtest.h>

#include "protocol/ronny_protocol.h"
#include "recording/timed_decoder.hpp"
#include "recording/timed_event_json.hpp"

namespace ronny::recording {
namespace {

Record record(Direction direction, uint64_t timeUs, std::vector<uint8_t> bytes, bool afterDamage = false)
{
    Record made;
    made.direction = direction;
    made.timeUs = timeUs;
    made.bytes = std::move(bytes);
    made.followsDamage = afterDamage;
    return made;
}

std::vector<uint8_t> relayFrame()
{
    const uint16_t mm[RONNY_IR_COUNT] = {100, 200, 300, 400, 500};
    std::vector<uint8_t> frame(RONNY_LEN_SENSOR_RELAY);
    ronny_pack_sensor_relay(frame.data(), frame.size(), mm);
    return frame;
}

std::vector<TimedEvent> decodeAll(const std::vector<Record> &records)
{
    TimedDecoder decoder;
    std::vector<TimedEvent> events;
    for (const Record &r : records)
        decoder.feed(r, events);
    decoder.finish(events);
    return events;
}

TEST(TimedDecoder, AFrameSplitOverRecordsTakesTheTimeOfItsHeader)
{
    const auto frame = relayFrame();
    const auto events = decodeAll({
        record(Direction::Received, 1000, {frame.begin(), frame.begin() + 4}),
        record(Direction::Received, 2000, {frame.begin() + 4, frame.end()}),
    });
    ASSERT_EQ(events.size(), 1u);
    EXPECT_FALSE(events[0].event.isError);
    EXPECT_EQ(events[0].timeUs, 1000u);
    EXPECT_EQ(events[0].direction, Direction::Received);
    EXPECT_EQ(events[0].event.header, RONNY_HDR_SENSOR_RELAY);
}

TEST(TimedDecoder, SentBytesInTheMiddleOfAReceivedFrameDoNotMix)
{
    const auto frame = relayFrame();
    const auto events = decodeAll({
        record(Direction::Received, 1000, {frame.begin(), frame.begin() + 6}),
        record(Direction::Sent, 1500, {RONNY_HDR_DRIVE_FORWARD}),
        record(Direction::Received, 2000, {frame.begin() + 6, frame.end()}),
    });
    ASSERT_EQ(events.size(), 2u);
    EXPECT_EQ(events[0].direction, Direction::Sent);
    EXPECT_EQ(events[0].event.header, RONNY_HDR_DRIVE_FORWARD);
    EXPECT_EQ(events[0].event.offset, 0u); // offsets count each direction's own stream
    EXPECT_EQ(events[0].timeUs, 1500u);
    EXPECT_EQ(events[1].direction, Direction::Received);
    EXPECT_FALSE(events[1].event.isError);
    EXPECT_EQ(events[1].timeUs, 1000u);
}

TEST(TimedDecoder, DamageEndsTheFrameItCut)
{
    const auto frame = relayFrame();
    const auto events = decodeAll({
        record(Direction::Received, 1000, {frame.begin(), frame.begin() + 5}),
        record(Direction::Received, 3000, frame, true),
    });
    ASSERT_EQ(events.size(), 2u);
    EXPECT_TRUE(events[0].event.isError);
    EXPECT_EQ(events[0].event.error, RONNY_ERROR_TRUNCATED);
    EXPECT_EQ(events[0].timeUs, 1000u);
    EXPECT_FALSE(events[1].event.isError);
    EXPECT_EQ(events[1].timeUs, 3000u);
    EXPECT_EQ(events[1].event.offset, 5u);
}

TEST(TimedDecoder, ManyRecordsKeepTheRightTimes)
{
    // Long enough that old record times are forgotten along the way.
    std::vector<Record> records;
    const auto frame = relayFrame();
    for (uint64_t i = 0; i < 200; ++i) {
        records.push_back(record(Direction::Received, i * 100, {frame.begin(), frame.begin() + 3}));
        records.push_back(record(Direction::Received, i * 100 + 50, {frame.begin() + 3, frame.end()}));
    }
    const auto events = decodeAll(records);
    ASSERT_EQ(events.size(), 200u);
    for (uint64_t i = 0; i < events.size(); ++i)
        EXPECT_EQ(events[i].timeUs, i * 100) << i;
}

TEST(TimedDecoder, JsonLinesStartWithTimeAndDirection)
{
    const auto events = decodeAll({record(Direction::Sent, 1250000, {RONNY_HDR_TURN_LEFT})});
    ASSERT_EQ(events.size(), 1u);
    EXPECT_EQ(toJson(events[0]).dump(),
              R"({"t":1.25,"dir":"tx","offset":0,"header":"0xc3","type":"turn_left","from":"pc","to":"control"})");
}

} // namespace
} // namespace ronny::recording
