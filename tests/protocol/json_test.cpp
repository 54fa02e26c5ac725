// The C++ layer: typed messages, the exact JSON lines of `ronny decode`
// (key order offset, header, type, from, to, fields; errors type, kind,
// offset, byte) and fromJson's handling of bad input.
#include <gtest/gtest.h>

#include "protocol/ronny_message.hpp"
#include "protocol/ronny_message_json.hpp"
#include "tests/protocol/event_log.hpp"
#include "tests/protocol/golden_vectors.h"

namespace {

using ronny::test::Bytes;
using nlohmann::json;
using nlohmann::ordered_json;

ronny_dialect dialectOf(const golden_vector &vector)
{
    return (vector.dialects & GOLDEN_IN_STANDARD) ? RONNY_DIALECT_STANDARD : RONNY_DIALECT_2015;
}

std::vector<ronny::Event> decodeAll(ronny_dialect dialect, const Bytes &bytes)
{
    ronny::Decoder decoder(dialect);
    std::vector<ronny::Event> events = decoder.feed(bytes);
    decoder.finish(events);
    return events;
}

// Every golden vector, decoded by the C++ Decoder, prints exactly the line
// written in golden_vectors.c (same keys, same order, same value types).
TEST(Json, GoldenVectorsPrintTheSpecifiedLines)
{
    for (size_t i = 0; i < golden_vector_count; ++i) {
        const golden_vector &vector = golden_vectors[i];
        SCOPED_TRACE(vector.json);
        const auto events =
            decodeAll(dialectOf(vector), Bytes(vector.bytes, vector.bytes + vector.length));
        ASSERT_EQ(events.size(), 1u);
        EXPECT_EQ(ronny::toJson(events[0]).dump(), ordered_json::parse(vector.json).dump());
    }
}

// The typed message matches the C message, and its facts the table.
TEST(Json, TypedMessagesAgreeWithTheC)
{
    for (size_t i = 0; i < golden_vector_count; ++i) {
        const golden_vector &vector = golden_vectors[i];
        const ronny::Message message = ronny::fromC(vector.message);
        SCOPED_TRACE(vector.json);
        EXPECT_EQ(ronny::idOf(message), vector.id);
        EXPECT_EQ(ronny::headerOf(message), vector.bytes[0]);
        EXPECT_EQ(ronny::nameOf(message), ronny_message_name(vector.id));
        EXPECT_TRUE(ronny::test::messagesEqual(ronny::toC(message), vector.message));
        EXPECT_EQ(ronny::encode(message), Bytes(vector.bytes, vector.bytes + vector.length));
    }
}

TEST(Json, FromJsonOfEachGoldenLineEncodesTheGoldenBytes)
{
    for (size_t i = 0; i < golden_vector_count; ++i) {
        const golden_vector &vector = golden_vectors[i];
        SCOPED_TRACE(vector.json);
        const ronny::Message message = ronny::fromJson(json::parse(vector.json), dialectOf(vector));
        EXPECT_EQ(ronny::encode(message), Bytes(vector.bytes, vector.bytes + vector.length));
    }
}

TEST(Json, ErrorLines)
{
    const auto events = decodeAll(RONNY_DIALECT_STANDARD,
                                  {0x7F, RONNY_HDR_POSITION, 40, 1, RONNY_HDR_SENSOR_RELAY, 0});
    ASSERT_EQ(events.size(), 5u);
    EXPECT_EQ(ronny::toJson(events[0]).dump(),
              R"({"type":"error","kind":"unknown_header","offset":0,"byte":"0x7f"})");
    EXPECT_EQ(ronny::toJson(events[1]).dump(),
              R"({"type":"error","kind":"invalid_payload","offset":1,"byte":"0x30"})");
    // 40 (0x28) and 1 are no headers.
    EXPECT_EQ(ronny::toJson(events[2]).dump(),
              R"({"type":"error","kind":"unknown_header","offset":2,"byte":"0x28"})");
    EXPECT_EQ(ronny::toJson(events[4]).dump(),
              R"({"type":"error","kind":"truncated","offset":4,"byte":"0xb0"})");
}

TEST(Json, OffsetCountsFromTheStreamStart)
{
    const auto events = decodeAll(RONNY_DIALECT_STANDARD,
                                  {RONNY_HDR_TAPE_FOUND, 0x00, RONNY_HDR_SET_KD, 145});
    ASSERT_EQ(events.size(), 3u);
    EXPECT_EQ(ronny::toJson(events[2]).dump(),
              R"({"offset":2,"header":"0xc8","type":"set_kd","from":"pc","to":"control","value":145})");
}

TEST(Json, HexByteIsLowerCaseWithTwoDigits)
{
    EXPECT_EQ(ronny::hexByte(0x05), "0x05");
    EXPECT_EQ(ronny::hexByte(0x4F), "0x4f");
    EXPECT_EQ(ronny::hexByte(0xFF), "0xff");
}

TEST(Json, FieldsToJsonHasOnlyTypeAndFields)
{
    ronny_message goal{};
    goal.id = RONNY_MSG_MAPPED_GOAL;
    goal.u.coordinates.x = 7;
    goal.u.coordinates.y = 8;
    EXPECT_EQ(ronny::fieldsToJson(ronny::fromC(goal)).dump(),
              R"({"type":"mapped_goal","x":7,"y":8})");
}

TEST(Json, OffsetFromAndToAreIgnored)
{
    const json object = json::parse(
        R"({"offset":99,"from":"nobody","to":"nowhere","type":"set_motor_trim","value":-5})");
    const ronny::Message message = ronny::fromJson(object);
    EXPECT_EQ(ronny::encode(message), Bytes({RONNY_HDR_SET_MOTOR_TRIM, 0xFB}));
}

// fromJson names the problem for everything it cannot encode.
void expectRejected(const char *line, const std::string &mentioned,
                    ronny_dialect dialect = RONNY_DIALECT_STANDARD)
{
    SCOPED_TRACE(line);
    try {
        ronny::fromJson(json::parse(line), dialect);
        ADD_FAILURE() << "accepted";
    } catch (const std::invalid_argument &problem) {
        EXPECT_NE(std::string(problem.what()).find(mentioned), std::string::npos)
            << "message: " << problem.what();
    }
}

TEST(Json, BadObjectsAreRejectedWithAReason)
{
    expectRejected(R"({"type":"teleport"})", "teleport");
    expectRejected(R"({"x":1,"y":2})", "type");
    expectRejected(R"({"type":"position","x":1})", "y");
    expectRejected(R"({"type":"position","x":33,"y":0})", "x");
    expectRejected(R"({"type":"mapped_goal","x":0,"y":-1})", "y");
    expectRejected(R"({"type":"set_kp","value":256})", "value");
    expectRejected(R"({"type":"set_motor_trim","value":-129})", "value");
    expectRejected(R"({"type":"odometry","distance_mm":128,"rotation_deg":0})", "distance_mm");
    expectRejected(R"({"type":"sensor_relay","left_rear":1,"left_front":2,"right_front":3,"right_rear":65536,"front":5})",
                   "right_rear");
    expectRejected(R"({"type":"set_kd","value":"lots"})", "value");
    expectRejected(R"([1,2,3])", "object");
}

// The dialect decides what "odometry" means and whether the report exists.
TEST(Json, DialectSelectsTheEntry)
{
    const json oldOdometry = json::parse(R"({"type":"odometry","distance_mm":100})");
    EXPECT_EQ(ronny::encode(ronny::fromJson(oldOdometry, RONNY_DIALECT_2015)),
              Bytes({RONNY_HDR_ODOMETRY, 100}));
    expectRejected(R"({"type":"odometry","distance_mm":100})", "rotation_deg");
    expectRejected(R"({"type":"comm_error_report","bus_header":"0xd1"})", "comm_error_report");
    EXPECT_EQ(ronny::encode(ronny::fromJson(
                  json::parse(R"({"type":"comm_error_report","bus_header":"0xd1"})"),
                  RONNY_DIALECT_2015)),
              Bytes({'F', 'E', 'L', 0xD1}));
}

TEST(Json, EncodeRejectsAnOutOfRangeMessage)
{
    ronny::Msg<RONNY_MSG_POSITION> position;
    position.x = 33;
    position.y = 0;
    EXPECT_THROW(ronny::encode(position), std::invalid_argument);
    EXPECT_THROW(ronny::encode(ronny::Message{}), std::invalid_argument);
}

} // namespace
