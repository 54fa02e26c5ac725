// Golden vectors in both directions: the spec's bytes decode to the spec's
// fields, and every encoder (ronny_pack and each ronny_pack_<fn>) produces
// the spec's bytes. Table-driven, so a new table row without a golden vector
// or a row that disagrees with the specification fails here.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "tests/protocol/event_log.hpp"
#include "tests/protocol/golden_vectors.h"

namespace {

using ronny::test::Bytes;

Bytes bytesOf(const golden_vector &vector)
{
    return Bytes(vector.bytes, vector.bytes + vector.length);
}

bool inDialect(const golden_vector &vector, ronny_dialect dialect)
{
    return (vector.dialects & (dialect == RONNY_DIALECT_2015 ? GOLDEN_IN_2015 : GOLDEN_IN_STANDARD)) != 0;
}

const ronny_dialect kDialects[] = {RONNY_DIALECT_STANDARD, RONNY_DIALECT_2015};

struct Entry {
    ronny_msg_id id;
    const char *ident;
    uint8_t header;
    uint8_t length;
};
#define ENTRY(ident, fn, header, name, from, to, payload, cast) \
    {RONNY_MSG_##ident, #ident, RONNY_HDR_##ident, RONNY_LEN_##ident},
const Entry kEntries[] = {RONNY_MESSAGES_ALL(ENTRY)};
#undef ENTRY

TEST(GoldenCoverage, EveryTableEntryHasAGoldenVector)
{
    for (const Entry &entry : kEntries) {
        size_t vectors = 0;
        for (size_t i = 0; i < golden_vector_count; ++i)
            vectors += golden_vectors[i].id == entry.id;
        EXPECT_GE(vectors, 1u) << entry.ident << " has no golden vector in golden_vectors.c";
    }
}

// The header constant and frame length of every entry are the spec's.
TEST(GoldenCoverage, TableHeadersAndLengthsMatchTheSpecification)
{
    for (const Entry &entry : kEntries) {
        for (size_t i = 0; i < golden_vector_count; ++i) {
            const golden_vector &vector = golden_vectors[i];
            if (vector.id != entry.id)
                continue;
            SCOPED_TRACE(entry.ident);
            EXPECT_EQ(entry.header, vector.bytes[0]);
            EXPECT_EQ(entry.length, vector.length);
            EXPECT_EQ(vector.message.id, vector.id);
        }
    }
}

// Exactly the spec's headers are known in each dialect, with the spec's
// lengths; every other byte value is not a header.
TEST(GoldenCoverage, LookupKnowsExactlyTheSpecifiedHeaders)
{
    for (ronny_dialect dialect : kDialects) {
        for (unsigned byte = 0; byte < 256; ++byte) {
            SCOPED_TRACE("dialect " + std::to_string(dialect) + " byte " + std::to_string(byte));
            const golden_vector *expected = nullptr;
            for (size_t i = 0; i < golden_vector_count; ++i)
                if (inDialect(golden_vectors[i], dialect) && golden_vectors[i].bytes[0] == byte)
                    expected = &golden_vectors[i];
            const uint8_t header = static_cast<uint8_t>(byte);
            if (expected) {
                EXPECT_EQ(ronny_lookup(dialect, header), expected->id);
                EXPECT_EQ(ronny_frame_length(dialect, header), expected->length);
            } else {
                EXPECT_EQ(ronny_lookup(dialect, header), RONNY_MSG_COUNT);
                EXPECT_EQ(ronny_frame_length(dialect, header), 0);
            }
        }
    }
}

class Golden : public ::testing::TestWithParam<size_t> {
protected:
    const golden_vector &vector() const { return golden_vectors[GetParam()]; }
};

TEST_P(Golden, UnpackGivesTheSpecifiedFields)
{
    for (ronny_dialect dialect : kDialects) {
        if (!inDialect(vector(), dialect))
            continue;
        ronny_message decoded{};
        ASSERT_EQ(ronny_unpack(dialect, vector().bytes, vector().length, &decoded), 1);
        EXPECT_TRUE(ronny::test::messagesEqual(decoded, vector().message))
            << ronny::test::describeMessage(decoded) << " vs "
            << ronny::test::describeMessage(vector().message);
    }
}

TEST_P(Golden, UnpackRejectsAWrongLength)
{
    for (ronny_dialect dialect : kDialects) {
        if (!inDialect(vector(), dialect))
            continue;
        uint8_t longer[RONNY_MAX_FRAME + 1] = {};
        std::copy(vector().bytes, vector().bytes + vector().length, longer);
        ronny_message decoded{};
        EXPECT_EQ(ronny_unpack(dialect, longer, vector().length + 1u, &decoded), 0);
        EXPECT_EQ(ronny_unpack(dialect, vector().bytes, vector().length - 1u, &decoded), 0);
    }
}

TEST_P(Golden, StreamingDecoderEmitsOneMessage)
{
    for (ronny_dialect dialect : kDialects) {
        if (!inDialect(vector(), dialect))
            continue;
        const ronny::test::DecodeResult result = ronny::test::decodeWhole(dialect, bytesOf(vector()));
        ASSERT_EQ(result.events.size(), 1u);
        const ronny::test::LoggedEvent &event = result.events[0];
        EXPECT_EQ(event.kind, RONNY_EVENT_MESSAGE);
        EXPECT_EQ(event.offset, 0u);
        EXPECT_EQ(event.header, vector().bytes[0]);
        EXPECT_EQ(event.frame, bytesOf(vector()));
        EXPECT_TRUE(ronny::test::messagesEqual(event.message, vector().message));
        EXPECT_EQ(result.counters.messages, 1u);
        EXPECT_EQ(result.counters.bytes, vector().length);
    }
}

TEST_P(Golden, PackGivesTheSpecifiedBytes)
{
    uint8_t buffer[RONNY_MAX_FRAME + 4] = {};
    ASSERT_EQ(ronny_pack(&vector().message, buffer, sizeof buffer), vector().length);
    EXPECT_EQ(Bytes(buffer, buffer + vector().length), bytesOf(vector()));
}

TEST_P(Golden, PackRefusesABufferTooSmall)
{
    uint8_t buffer[RONNY_MAX_FRAME] = {};
    EXPECT_EQ(ronny_pack(&vector().message, buffer, vector().length - 1u), 0u);
}

// Each generated ronny_pack_<fn>, called with the vector's fields.
#define ARGS_NONE(m)
#define ARGS_COORDINATES(m) , (m).u.coordinates.x, (m).u.coordinates.y
#define ARGS_DISTANCES(m) , (m).u.distances_mm
#define ARGS_ODOMETRY(m) , (m).u.odometry.distance_mm, (m).u.odometry.rotation_deg
#define ARGS_DISTANCE_ONLY(m) , (m).u.odometry.distance_mm
#define ARGS_BYTE(m) , (m).u.value
#define ARGS_SIGNED_BYTE(m) , (m).u.signed_value
#define ARGS_BUS_ERROR(m) , (m).u.bus_header
#define ARGS_REGULATOR(m) , (m).u.regulator.kp_byte, (m).u.regulator.kd_byte, (m).u.regulator.trim
#define ARGS_BUS_HEALTH(m)                                                                   \
    , (m).u.bus_health.arbitration_lost, (m).u.bus_health.retries,                           \
        (m).u.bus_health.dropped_frames, (m).u.bus_health.uart_overruns
#define ARGS_MISSION_PHASE(m) , (m).u.mission_phase.phase, (m).u.mission_phase.x, (m).u.mission_phase.y
#define ARGS_CALIBRATION_WRITE(m) , (m).u.calibration_write.field, (m).u.calibration_write.value
#define ARGS_CALIBRATION(m)                                                                  \
    , (m).u.calibration.status, (m).u.calibration.version, (m).u.calibration.field,          \
        (m).u.calibration.value

size_t packWithItsOwnFunction(const ronny_message &m, uint8_t *buffer, size_t cap)
{
    switch (m.id) {
#define CALL_PACK(ident, fn, header, name, from, to, payload, cast) \
    case RONNY_MSG_##ident:                                         \
        return ronny_pack_##fn(buffer, cap ARGS_##payload(m));
        RONNY_MESSAGES_ALL(CALL_PACK)
#undef CALL_PACK
    default:
        ADD_FAILURE() << "message id " << int(m.id) << " has no pack function";
        return 0;
    }
}

TEST_P(Golden, GeneratedPackFunctionGivesTheSpecifiedBytes)
{
    uint8_t buffer[RONNY_MAX_FRAME + 4] = {};
    ASSERT_EQ(packWithItsOwnFunction(vector().message, buffer, sizeof buffer), vector().length);
    EXPECT_EQ(Bytes(buffer, buffer + vector().length), bytesOf(vector()));
    EXPECT_EQ(packWithItsOwnFunction(vector().message, buffer, vector().length - 1u), 0u);
}

std::vector<size_t> allVectorIndices()
{
    std::vector<size_t> indices;
    for (size_t i = 0; i < golden_vector_count; ++i)
        indices.push_back(i);
    return indices;
}

std::string vectorName(const ::testing::TestParamInfo<size_t> &info)
{
    return std::string(ronny_message_name(golden_vectors[info.param].id)) + "_" +
           std::to_string(info.param);
}

INSTANTIATE_TEST_SUITE_P(AllVectors, Golden, ::testing::ValuesIn(allVectorIndices()), vectorName);

// Out-of-range coordinates cannot be encoded (33 is one past the map).
TEST(GoldenLimits, CoordinateAbove32IsNotEncoded)
{
    uint8_t buffer[RONNY_MAX_FRAME] = {};
    EXPECT_EQ(ronny_pack_position(buffer, sizeof buffer, 33, 0), 0u);
    EXPECT_EQ(ronny_pack_mapped_square(buffer, sizeof buffer, 0, 33), 0u);
    EXPECT_EQ(ronny_pack_mapped_wall(buffer, sizeof buffer, 255, 255), 0u);
    EXPECT_EQ(ronny_pack_mapped_goal(buffer, sizeof buffer, 32, 33), 0u);
    EXPECT_EQ(ronny_pack_mapped_goal(buffer, sizeof buffer, 32, 32), size_t{RONNY_LEN_MAPPED_GOAL});
    ronny_message position{};
    position.id = RONNY_MSG_POSITION;
    position.u.coordinates.x = 33;
    EXPECT_EQ(ronny_message_valid(&position), 0);
    position.u.coordinates.x = 32;
    EXPECT_EQ(ronny_message_valid(&position), 1);
}

// The mission phases are 0 to 12 (docs/protocol.md); 13 is one past the last and
// neither encodes nor decodes, nor does a square off the map.
TEST(GoldenLimits, MissionPhaseAbove12IsNotEncodedNorDecoded)
{
    EXPECT_EQ(RONNY_MISSION_PHASE_COUNT, 13);
    EXPECT_STREQ(ronny_mission_phase_name(0), "idle");
    EXPECT_STREQ(ronny_mission_phase_name(5), "navigate_to_goal");
    EXPECT_STREQ(ronny_mission_phase_name(12), "manual");
    EXPECT_STREQ(ronny_mission_phase_name(13), "?");
    uint8_t buffer[RONNY_MAX_FRAME] = {};
    EXPECT_EQ(ronny_pack_mission_phase(buffer, sizeof buffer, 13, 16, 16), 0u);
    EXPECT_EQ(ronny_pack_mission_phase(buffer, sizeof buffer, 12, 33, 16), 0u);
    EXPECT_EQ(ronny_pack_mission_phase(buffer, sizeof buffer, 12, 32, 32), size_t{RONNY_LEN_MISSION_PHASE});
    const uint8_t phase13[] = {0x37, 0x0D, 0x10, 0x10};
    const uint8_t square33[] = {0x37, 0x01, 0x21, 0x10};
    ronny_message out{};
    EXPECT_EQ(ronny_unpack(RONNY_DIALECT_STANDARD, phase13, sizeof phase13, &out), 0);
    EXPECT_EQ(ronny_unpack(RONNY_DIALECT_STANDARD, square33, sizeof square33, &out), 0);
    // The 2015 robot had no such message: 0x37 is an unknown header there.
    EXPECT_EQ(ronny_frame_length(RONNY_DIALECT_2015, 0x37), 0u);
    EXPECT_EQ(ronny_frame_length(RONNY_DIALECT_2015, 0xCC), 0u);
}

// Out-of-range IR readings: 0 below, 65535 above (the 2015 documentation's 65536
// does not fit, 2015 system section 7.1).
TEST(GoldenLimits, IrRangeMarkers)
{
    EXPECT_EQ(RONNY_IR_BELOW_RANGE, 0u);
    EXPECT_EQ(RONNY_IR_ABOVE_RANGE, 65535u);
    EXPECT_EQ(RONNY_MAP_MAX_COORDINATE, 32u);
}

TEST(GoldenLimits, UnknownIdIsNotEncoded)
{
    uint8_t buffer[RONNY_MAX_FRAME] = {};
    ronny_message unknown{};
    unknown.id = RONNY_MSG_COUNT;
    EXPECT_EQ(ronny_pack(&unknown, buffer, sizeof buffer), 0u);
}

} // namespace
