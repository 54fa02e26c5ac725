// Encode/decode round trips for every table entry with many field values:
// C pack -> unpack, C pack -> streaming decoder, C++ encode, and JSON
// (toJson -> fromJson -> encode gives the same frame).
#include <gtest/gtest.h>

#include <random>

#include "protocol/ronny_message.hpp"
#include "protocol/ronny_message_json.hpp"
#include "tests/protocol/event_log.hpp"

namespace {

using ronny::test::Bytes;

struct RoundTripEntry {
    ronny_msg_id id;
    const char *ident;
};
#define ENTRY(ident, fn, header, name, from, to, payload, cast) {RONNY_MSG_##ident, #ident},
const RoundTripEntry kRoundTripEntries[] = {RONNY_MESSAGES_ALL(ENTRY)};
#undef ENTRY

// The dialect that decodes this entry's header as this entry.
ronny_dialect dialectFor(ronny_msg_id id)
{
    const uint8_t header = ronny_info(id)->header;
    return ronny_lookup(RONNY_DIALECT_STANDARD, header) == id ? RONNY_DIALECT_STANDARD
                                                              : RONNY_DIALECT_2015;
}

// A message of this entry with random in-range fields.
ronny_message randomMessage(ronny_msg_id id, std::mt19937 &random)
{
    std::uniform_int_distribution<int> coordinate(0, RONNY_MAP_MAX_COORDINATE);
    std::uniform_int_distribution<int> byte(0, 255);
    std::uniform_int_distribution<int> signedByte(-128, 127);
    std::uniform_int_distribution<int> distance(0, 65535);
    ronny_message m{};
    m.id = uint8_t(id);
    switch (ronny_info(id)->payload) {
    case RONNY_PAYLOAD_COORDINATES:
        m.u.coordinates.x = uint8_t(coordinate(random));
        m.u.coordinates.y = uint8_t(coordinate(random));
        break;
    case RONNY_PAYLOAD_DISTANCES:
        for (uint16_t &mm : m.u.distances_mm)
            mm = uint16_t(distance(random));
        break;
    case RONNY_PAYLOAD_ODOMETRY:
        m.u.odometry.distance_mm = int8_t(signedByte(random));
        m.u.odometry.rotation_deg = int8_t(signedByte(random));
        break;
    case RONNY_PAYLOAD_DISTANCE_ONLY:
        m.u.odometry.distance_mm = int8_t(signedByte(random));
        break;
    case RONNY_PAYLOAD_BYTE:
        m.u.value = uint8_t(byte(random));
        break;
    case RONNY_PAYLOAD_SIGNED_BYTE:
        m.u.signed_value = int8_t(signedByte(random));
        break;
    case RONNY_PAYLOAD_BUS_ERROR:
        m.u.bus_header = uint8_t(byte(random));
        break;
    case RONNY_PAYLOAD_REGULATOR:
        m.u.regulator.kp_byte = uint8_t(byte(random));
        m.u.regulator.kd_byte = uint8_t(byte(random));
        m.u.regulator.trim = int8_t(signedByte(random));
        break;
    case RONNY_PAYLOAD_BUS_HEALTH:
        m.u.bus_health.arbitration_lost = uint16_t(distance(random));
        m.u.bus_health.retries = uint16_t(distance(random));
        m.u.bus_health.dropped_frames = uint16_t(distance(random));
        m.u.bus_health.uart_overruns = uint16_t(distance(random));
        break;
    case RONNY_PAYLOAD_MISSION_PHASE:
        m.u.mission_phase.phase = uint8_t(byte(random) % RONNY_MISSION_PHASE_COUNT);
        m.u.mission_phase.x = uint8_t(coordinate(random));
        m.u.mission_phase.y = uint8_t(coordinate(random));
        break;
    case RONNY_PAYLOAD_CALIBRATION_WRITE:
        m.u.calibration_write.field = uint8_t(byte(random));
        m.u.calibration_write.value = int16_t(distance(random) - 32768);
        break;
    case RONNY_PAYLOAD_CALIBRATION:
        m.u.calibration.status = uint8_t(byte(random) % RONNY_CALIBRATION_STATUS_COUNT);
        m.u.calibration.version = uint8_t(byte(random));
        m.u.calibration.field = uint8_t(byte(random));
        m.u.calibration.value = int16_t(distance(random) - 32768);
        break;
    default:
        break;
    }
    return m;
}

Bytes pack(const ronny_message &m)
{
    uint8_t frame[RONNY_MAX_FRAME];
    const size_t length = ronny_pack(&m, frame, sizeof frame);
    return Bytes(frame, frame + length);
}

TEST(RoundTrip, CPackThenUnpack)
{
    std::mt19937 random(42);
    for (const RoundTripEntry &entry : kRoundTripEntries) {
        SCOPED_TRACE(entry.ident);
        for (int trial = 0; trial < 200; ++trial) {
            const ronny_message original = randomMessage(entry.id, random);
            const Bytes frame = pack(original);
            ASSERT_EQ(frame.size(), ronny_info(entry.id)->length);
            ronny_message decoded{};
            ASSERT_EQ(ronny_unpack(dialectFor(entry.id), frame.data(), frame.size(), &decoded), 1);
            ASSERT_TRUE(ronny::test::messagesEqual(decoded, original))
                << ronny::test::describeMessage(original);
        }
    }
}

// All entries of a dialect back to back through the streaming decoder.
TEST(RoundTrip, CPackThenStreamingDecoder)
{
    std::mt19937 random(7);
    for (ronny_dialect dialect : {RONNY_DIALECT_STANDARD, RONNY_DIALECT_2015}) {
        Bytes stream;
        std::vector<ronny_message> sent;
        for (int round = 0; round < 20; ++round)
            for (const RoundTripEntry &entry : kRoundTripEntries) {
                if (ronny_lookup(dialect, ronny_info(entry.id)->header) != entry.id)
                    continue;
                sent.push_back(randomMessage(entry.id, random));
                const Bytes frame = pack(sent.back());
                stream.insert(stream.end(), frame.begin(), frame.end());
            }
        const ronny::test::DecodeResult result = ronny::test::decodeWhole(dialect, stream);
        ASSERT_EQ(result.events.size(), sent.size());
        for (size_t i = 0; i < sent.size(); ++i) {
            ASSERT_EQ(result.events[i].kind, RONNY_EVENT_MESSAGE);
            EXPECT_TRUE(ronny::test::messagesEqual(result.events[i].message, sent[i]))
                << ronny::test::describeMessage(sent[i]);
        }
        EXPECT_EQ(result.counters.messages, sent.size());
        EXPECT_EQ(result.counters.bytes, stream.size());
    }
}

TEST(RoundTrip, CppEncodeMatchesCPackAndDecodesBack)
{
    std::mt19937 random(99);
    for (const RoundTripEntry &entry : kRoundTripEntries) {
        SCOPED_TRACE(entry.ident);
        for (int trial = 0; trial < 50; ++trial) {
            const ronny_message original = randomMessage(entry.id, random);
            const ronny::Message typed = ronny::fromC(original);
            const std::vector<uint8_t> frame = ronny::encode(typed);
            ASSERT_EQ(frame, pack(original));
            ronny::Decoder decoder(dialectFor(entry.id));
            std::vector<ronny::Event> events = decoder.feed(frame);
            decoder.finish(events);
            ASSERT_EQ(events.size(), 1u);
            ASSERT_FALSE(events[0].isError);
            EXPECT_TRUE(ronny::test::messagesEqual(ronny::toC(events[0].message), original));
            EXPECT_EQ(events[0].frame, frame);
        }
    }
}

TEST(RoundTrip, JsonLineBackToTheSameFrame)
{
    std::mt19937 random(2015);
    for (const RoundTripEntry &entry : kRoundTripEntries) {
        SCOPED_TRACE(entry.ident);
        const ronny_dialect dialect = dialectFor(entry.id);
        for (int trial = 0; trial < 50; ++trial) {
            const Bytes frame = pack(randomMessage(entry.id, random));
            ronny::Decoder decoder(dialect);
            std::vector<ronny::Event> events = decoder.feed(frame);
            decoder.finish(events);
            ASSERT_EQ(events.size(), 1u);
            // Through text, as `ronny decode | ronny encode` does.
            const std::string line = ronny::toJson(events[0]).dump();
            const ronny::Message again = ronny::fromJson(nlohmann::json::parse(line), dialect);
            ASSERT_EQ(ronny::encode(again), frame) << line;
        }
    }
}

} // namespace
