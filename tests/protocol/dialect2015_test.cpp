// The 2015 dialect: what the original communication unit really sent
// (2015 system section 2.3) next to the standard dialect of its table.
#include <gtest/gtest.h>

#include "tests/protocol/event_log.hpp"

namespace {

using namespace ronny::test;

const ronny_dialect kStd = RONNY_DIALECT_STANDARD;
const ronny_dialect k2015 = RONNY_DIALECT_2015;

// 41 64 31: in 2015 one data byte, so 0x31 is the next header; in the
// standard dialect 0x31 is the rotation byte.
TEST(Dialect2015, OdometryHasOneDataByte)
{
    const Bytes stream = {RONNY_HDR_ODOMETRY, 100, RONNY_HDR_AUTONOMOUS_MODE};
    const DecodeResult old = decodeWhole(k2015, stream);
    ASSERT_EQ(summarize(old.events),
              std::vector<Seen>({message(RONNY_MSG_ODOMETRY_2015, 0, RONNY_HDR_ODOMETRY),
                                 message(RONNY_MSG_AUTONOMOUS_MODE, 2, RONNY_HDR_AUTONOMOUS_MODE)}));
    EXPECT_EQ(old.events[0].message.u.odometry.distance_mm, 100);
    EXPECT_EQ(old.events[0].frame, Bytes({RONNY_HDR_ODOMETRY, 100}));

    const DecodeResult standard = decodeWhole(kStd, stream);
    ASSERT_EQ(summarize(standard.events),
              std::vector<Seen>({message(RONNY_MSG_ODOMETRY, 0, RONNY_HDR_ODOMETRY)}));
    EXPECT_EQ(standard.events[0].message.u.odometry.distance_mm, 100);
    EXPECT_EQ(standard.events[0].message.u.odometry.rotation_deg, RONNY_HDR_AUTONOMOUS_MODE);
}

TEST(Dialect2015, OdometryDistanceIsSigned)
{
    const DecodeResult result = decodeWhole(k2015, {RONNY_HDR_ODOMETRY, 0x80});
    ASSERT_EQ(result.events.size(), 1u);
    EXPECT_EQ(result.events[0].message.u.odometry.distance_mm, -128);
}

TEST(Dialect2015, ErrorReportFEL)
{
    const Bytes stream = {'F', 'E', 'L', 0xD1, RONNY_HDR_TAPE_FOUND};
    const DecodeResult result = decodeWhole(k2015, stream);
    ASSERT_EQ(summarize(result.events),
              std::vector<Seen>({message(RONNY_MSG_COMM_ERROR_REPORT, 0, 'F'),
                                 message(RONNY_MSG_TAPE_FOUND, 4, RONNY_HDR_TAPE_FOUND)}));
    EXPECT_EQ(result.events[0].message.u.bus_header, 0xD1);
    EXPECT_EQ(result.events[0].frame, Bytes({'F', 'E', 'L', 0xD1}));
}

// Any bus header can be reported, including a known one and 'F' itself.
TEST(Dialect2015, ErrorReportCarriesAnyByte)
{
    for (unsigned bus = 0; bus < 256; ++bus) {
        const DecodeResult result = decodeWhole(k2015, {'F', 'E', 'L', uint8_t(bus)});
        ASSERT_EQ(summarize(result.events),
                  std::vector<Seen>({message(RONNY_MSG_COMM_ERROR_REPORT, 0, 'F')}))
            << "bus header " << bus;
        EXPECT_EQ(result.events[0].message.u.bus_header, bus);
    }
}

// 'F' without "EL" is no error report: it is a frame with a bad payload,
// so the decoder resumes right after the 'F'.
TEST(Dialect2015, FWithoutELIsAnInvalidPayload)
{
    const Bytes stream = {'F', RONNY_HDR_MANUAL_MODE, 'L', 0x00};
    const DecodeResult result = decodeWhole(k2015, stream);
    EXPECT_EQ(summarize(result.events),
              std::vector<Seen>({error(RONNY_ERROR_INVALID_PAYLOAD, 0, 'F'),
                                 message(RONNY_MSG_MANUAL_MODE, 1, RONNY_HDR_MANUAL_MODE),
                                 error(RONNY_ERROR_UNKNOWN_HEADER, 2, 'L'),
                                 error(RONNY_ERROR_UNKNOWN_HEADER, 3, 0x00)}));
}

// In the standard dialect 'F' (0x46), 'E' (0x45) and 'L' (0x4c) are no headers.
TEST(Dialect2015, FELIsUnknownInTheStandardDialect)
{
    const DecodeResult result = decodeWhole(kStd, {'F', 'E', 'L', RONNY_HDR_TAPE_FOUND});
    EXPECT_EQ(summarize(result.events),
              std::vector<Seen>({error(RONNY_ERROR_UNKNOWN_HEADER, 0, 'F'),
                                 error(RONNY_ERROR_UNKNOWN_HEADER, 1, 'E'),
                                 error(RONNY_ERROR_UNKNOWN_HEADER, 2, 'L'),
                                 message(RONNY_MSG_TAPE_FOUND, 3, RONNY_HDR_TAPE_FOUND)}));
    EXPECT_EQ(ronny_lookup(kStd, 'F'), RONNY_MSG_COUNT);
    EXPECT_EQ(ronny_lookup(k2015, 'F'), RONNY_MSG_COMM_ERROR_REPORT);
}

// The 2015 communication unit relayed readings under 0x40: the same message
// in both dialects; 0xb0 stays the relay in both.
TEST(Dialect2015, SensorReadingsUnder0x40InBothDialects)
{
    const uint16_t mm[RONNY_IR_COUNT] = {100, 200, 300, 400, 500};
    uint8_t frame[RONNY_MAX_FRAME];
    const size_t length = ronny_pack_sensor_readings(frame, sizeof frame, mm);
    for (ronny_dialect dialect : {kStd, k2015}) {
        const DecodeResult result = decodeWhole(dialect, Bytes(frame, frame + length));
        ASSERT_EQ(summarize(result.events),
                  std::vector<Seen>({message(RONNY_MSG_SENSOR_READINGS, 0, RONNY_HDR_SENSOR_READINGS)}));
        EXPECT_EQ(result.events[0].message.u.distances_mm[2], 300);
        EXPECT_EQ(ronny_lookup(dialect, RONNY_HDR_SENSOR_RELAY), RONNY_MSG_SENSOR_RELAY);
    }
}

TEST(Dialect2015, TruncatedErrorReport)
{
    const DecodeResult result = decodeWhole(k2015, {'F', 'E'});
    EXPECT_EQ(summarize(result.events),
              std::vector<Seen>({error(RONNY_ERROR_TRUNCATED, 0, 'F')}));
}

TEST(Dialect2015, PackFunctionsOfTheDialect)
{
    uint8_t frame[RONNY_MAX_FRAME];
    ASSERT_EQ(ronny_pack_odometry_2015(frame, sizeof frame, -7), size_t{RONNY_LEN_ODOMETRY_2015});
    ronny_message out{};
    ASSERT_EQ(ronny_unpack(k2015, frame, RONNY_LEN_ODOMETRY_2015, &out), 1);
    EXPECT_EQ(out.id, RONNY_MSG_ODOMETRY_2015);
    EXPECT_EQ(out.u.odometry.distance_mm, -7);
    // In the standard dialect the same two bytes are an incomplete frame.
    EXPECT_EQ(ronny_unpack(kStd, frame, RONNY_LEN_ODOMETRY_2015, &out), 0);

    ASSERT_EQ(ronny_pack_comm_error_report(frame, sizeof frame, 0x99),
              size_t{RONNY_LEN_COMM_ERROR_REPORT});
    EXPECT_EQ(Bytes(frame, frame + RONNY_LEN_COMM_ERROR_REPORT), Bytes({'F', 'E', 'L', 0x99}));
    EXPECT_EQ(ronny_unpack(kStd, frame, RONNY_LEN_COMM_ERROR_REPORT, &out), 0);
}

} // namespace
