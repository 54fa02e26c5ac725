#include <gtest/gtest.h>

#include <vector>

#include "core/bus/bus_address.h"
#include "core/sensor/sensor_unit.h"

namespace {

struct SentFrame {
    uint8_t address;
    std::vector<uint8_t> bytes;
};

// Records what the unit drives; can refuse frames like a full queue.
struct FakeHardware {
    std::vector<SentFrame> sent;
    std::vector<uint8_t> duties;
    bool refuse = false;

    static int bus_send(void *context, uint8_t address, const uint8_t *frame, uint8_t length)
    {
        auto *self = static_cast<FakeHardware *>(context);
        if (self->refuse) {
            return 0;
        }
        self->sent.push_back({address, std::vector<uint8_t>(frame, frame + length)});
        return 1;
    }

    static void set_reference_pwm(void *context, uint8_t duty)
    {
        static_cast<FakeHardware *>(context)->duties.push_back(duty);
    }
};

class SensorUnitTest : public ::testing::Test {
protected:
    void SetUp() override
    {
        sensor_unit_outputs outputs{&hw, &FakeHardware::bus_send, &FakeHardware::set_reference_pwm};
        sensor_unit_init(&unit, &outputs, 0);
    }

    ronny_message decode(const SentFrame &frame)
    {
        ronny_message message{};
        EXPECT_TRUE(ronny_unpack(RONNY_DIALECT_STANDARD, frame.bytes.data(), frame.bytes.size(),
                                 &message));
        return message;
    }

    void samples(uint16_t ir, uint16_t reflectance, uint32_t now_ms)
    {
        sensor_samples s{};
        for (uint16_t &value : s.ir_adc) {
            value = ir;
        }
        s.reflectance_adc = reflectance;
        sensor_unit_samples(&unit, &s, now_ms);
    }

    FakeHardware hw;
    sensor_unit unit{};
};

TEST_F(SensorUnitTest, InitSetsTheDefaultReference)
{
    ASSERT_EQ(hw.duties.size(), 1u);
    EXPECT_EQ(hw.duties[0], REFLECTANCE_DEFAULT_DUTY);
    EXPECT_TRUE(hw.sent.empty());
}

TEST_F(SensorUnitTest, SamplingIsDueEvery40Ms)
{
    EXPECT_TRUE(sensor_unit_samples_due(&unit, 0));
    samples(300, 0, 0);
    EXPECT_FALSE(sensor_unit_samples_due(&unit, 39));
    EXPECT_TRUE(sensor_unit_samples_due(&unit, 40));
    samples(300, 0, 43); // a late round does not shift the grid
    EXPECT_FALSE(sensor_unit_samples_due(&unit, 79));
    EXPECT_TRUE(sensor_unit_samples_due(&unit, 80));
}

TEST_F(SensorUnitTest, MissedRoundsAreSkippedNotCaughtUp)
{
    samples(300, 0, 0);
    samples(300, 0, 1000);
    EXPECT_FALSE(sensor_unit_samples_due(&unit, 1039));
    EXPECT_TRUE(sensor_unit_samples_due(&unit, 1040));
}

TEST_F(SensorUnitTest, TwentyFiveRoundsASecond)
{
    int rounds = 0;
    for (uint32_t now = 0; now < 1000; now++) {
        if (sensor_unit_samples_due(&unit, now)) {
            samples(300, 0, now);
            rounds++;
        }
    }
    EXPECT_EQ(rounds, 25);
    EXPECT_EQ(hw.sent.size(), 25u);
}

TEST_F(SensorUnitTest, ReadingsAreTheMeanOfTheLastTwoSentByGeneralCall)
{
    sensor_samples first{{300, 350, 30, 0, 30}, 0};
    sensor_samples second{{302, 352, 34, 500, 38}, 0};
    sensor_unit_samples(&unit, &first, 0);
    sensor_unit_samples(&unit, &second, 40);
    ASSERT_EQ(hw.sent.size(), 2u);
    EXPECT_EQ(hw.sent[1].address, BUS_ADDRESS_GENERAL_CALL);
    ronny_message message = decode(hw.sent[1]);
    ASSERT_EQ(message.id, RONNY_MSG_SENSOR_READINGS);
    EXPECT_EQ(message.u.distances_mm[0], ir_distance_mm(IR_MODEL_SHORT, 301));
    EXPECT_EQ(message.u.distances_mm[1], ir_distance_mm(IR_MODEL_SHORT, 351));
    EXPECT_EQ(message.u.distances_mm[2], ir_distance_mm(IR_MODEL_SHORT, 32));
    EXPECT_EQ(message.u.distances_mm[3], ir_distance_mm(IR_MODEL_SHORT, 250));
    EXPECT_EQ(message.u.distances_mm[4], ir_distance_mm(IR_MODEL_LONG, 34));
    // The first round reports its own samples.
    ronny_message first_message = decode(hw.sent[0]);
    EXPECT_EQ(first_message.u.distances_mm[4], ir_distance_mm(IR_MODEL_LONG, 30));
    EXPECT_EQ(sensor_unit_last_distances(&unit)[0], message.u.distances_mm[0]);
}

// The span ends and one value past each: too far is above range, too close
// below range.
TEST_F(SensorUnitTest, OutOfRangeMarkersReachTheBus)
{
    sensor_samples first{{189, 651, 650, 190, 139}, 0};
    sensor_unit_samples(&unit, &first, 0);
    ronny_message message = decode(hw.sent.at(0));
    EXPECT_EQ(message.u.distances_mm[0], RONNY_IR_ABOVE_RANGE);
    EXPECT_EQ(message.u.distances_mm[1], RONNY_IR_BELOW_RANGE);
    EXPECT_EQ(message.u.distances_mm[2], 71);
    EXPECT_EQ(message.u.distances_mm[3], 304);
    EXPECT_EQ(message.u.distances_mm[4], RONNY_IR_ABOVE_RANGE);
    sensor_samples close{{189, 651, 650, 190, 551}, 0};
    sensor_unit_samples(&unit, &close, 40);
    sensor_unit_samples(&unit, &close, 80);
    EXPECT_EQ(decode(hw.sent.at(2)).u.distances_mm[4], RONNY_IR_BELOW_RANGE);
}

// WHEEL_ENC_L forward (B low at the rising edge): on the 2015 harness that
// is the right wheel, so the robot turns left: positive rotation.
TEST_F(SensorUnitTest, OdometryAfterFiveTicks)
{
    for (int i = 0; i < 4; i++) {
        sensor_unit_encoder_edge(&unit, SENSOR_ENCODER_L, 1, 0, 0);
    }
    EXPECT_TRUE(hw.sent.empty());
    sensor_unit_encoder_edge(&unit, SENSOR_ENCODER_L, 1, 0, 0);
    ASSERT_EQ(hw.sent.size(), 1u);
    EXPECT_EQ(hw.sent[0].address, BUS_ADDRESS_GENERAL_CALL);
    ronny_message message = decode(hw.sent[0]);
    ASSERT_EQ(message.id, RONNY_MSG_ODOMETRY);
    // 5 right-wheel ticks: centre 5 * 90 / 256 = 1.76 mm, rotation
    // 5 * 165 / 256 = 3.22 degrees counter-clockwise.
    EXPECT_EQ(message.u.odometry.distance_mm, 1);
    EXPECT_EQ(message.u.odometry.rotation_deg, 3);
}

// WHEEL_ENC_R forward (B high): the left wheel, a right turn, negative.
TEST_F(SensorUnitTest, TheRightConnectorIsTheLeftWheel)
{
    for (int i = 0; i < 5; i++) {
        sensor_unit_encoder_edge(&unit, SENSOR_ENCODER_R, 1, 1, 0);
    }
    ASSERT_EQ(hw.sent.size(), 1u);
    ronny_message message = decode(hw.sent[0]);
    EXPECT_EQ(message.u.odometry.distance_mm, 1);
    EXPECT_EQ(message.u.odometry.rotation_deg, -4); // -3.22, rounded down
}

TEST_F(SensorUnitTest, BackwardTicksGiveNegativeDistance)
{
    for (int i = 0; i < 5; i++) {
        sensor_unit_encoder_edge(&unit, SENSOR_ENCODER_L, 1, 1, 0); // backward
        sensor_unit_encoder_edge(&unit, SENSOR_ENCODER_R, 1, 0, 0); // backward
    }
    ASSERT_GE(hw.sent.size(), 1u);
    ronny_message message = decode(hw.sent[0]);
    EXPECT_LT(message.u.odometry.distance_mm, 0);
}

TEST_F(SensorUnitTest, RefusedOdometryIsCarriedIntoTheNextMessage)
{
    hw.refuse = true;
    for (int i = 0; i < 5; i++) {
        sensor_unit_encoder_edge(&unit, SENSOR_ENCODER_L, 1, 0, 0);
        sensor_unit_encoder_edge(&unit, SENSOR_ENCODER_R, 1, 1, 0);
    }
    EXPECT_EQ(unit.counters.send_failures, 1u);
    hw.refuse = false;
    for (int i = 0; i < 5; i++) {
        sensor_unit_encoder_edge(&unit, SENSOR_ENCODER_L, 1, 0, 0);
        sensor_unit_encoder_edge(&unit, SENSOR_ENCODER_R, 1, 1, 0);
    }
    ASSERT_EQ(hw.sent.size(), 1u);
    // The message goes at the 18th tick: 18 * 90 / 256 = 6.33 mm, none lost
    // with the refused message (that would leave 9 * 90 / 256 = 3.16).
    EXPECT_EQ(decode(hw.sent[0]).u.odometry.distance_mm, 6);
    EXPECT_EQ(decode(hw.sent[0]).u.odometry.rotation_deg, 0);
}

TEST_F(SensorUnitTest, TapeEdgeSendsTapeFound)
{
    sensor_unit_comparator(&unit, 0, 10);
    EXPECT_TRUE(hw.sent.empty());
    sensor_unit_comparator(&unit, 1, 20);
    ASSERT_EQ(hw.sent.size(), 1u);
    EXPECT_EQ(hw.sent[0].address, BUS_ADDRESS_GENERAL_CALL);
    EXPECT_EQ(decode(hw.sent[0]).id, RONNY_MSG_TAPE_FOUND);
    EXPECT_EQ(hw.sent[0].bytes.size(), static_cast<size_t>(RONNY_LEN_TAPE_FOUND));
}

// The first ADC round calibrates the tape sensor, silently (2015 answered
// only 0xD0): reading 400 >> 2 = 100, reference 100 + 155 / 2 = 177.
TEST_F(SensorUnitTest, TheFirstRoundCalibratesAtPowerOn)
{
    samples(300, 400, 0);
    ASSERT_EQ(hw.duties.size(), 2u);
    EXPECT_EQ(hw.duties[1], 177);
    ASSERT_EQ(hw.sent.size(), 1u);
    EXPECT_EQ(decode(hw.sent[0]).id, RONNY_MSG_SENSOR_READINGS);
    EXPECT_EQ(unit.counters.calibrations, 0u);
    samples(300, 800, 40); // later rounds leave the reference alone
    EXPECT_EQ(hw.duties.size(), 2u);
}

// 0xD0: the latest reading (600 >> 2 = 150) sets the reference to
// 150 + 105 / 2 = 202; 0x70 carries the raw floor reading, 150.
TEST_F(SensorUnitTest, CalibrationSetsTheReferenceAndAnswersTheFloorReading)
{
    samples(300, 200, 0);
    samples(300, 600, 40);
    uint8_t calibrate[RONNY_LEN_CALIBRATE_TAPE_SENSOR];
    ASSERT_EQ(ronny_pack_calibrate_tape_sensor(calibrate, sizeof calibrate), sizeof calibrate);
    hw.sent.clear();
    sensor_unit_bus_frame(&unit, calibrate, sizeof calibrate, 50);

    ASSERT_EQ(hw.duties.size(), 3u);
    EXPECT_EQ(hw.duties[2], 202);
    EXPECT_EQ(sensor_unit_reference_duty(&unit), 202);
    ASSERT_EQ(hw.sent.size(), 1u);
    EXPECT_EQ(hw.sent[0].address, BUS_ADDRESS_COMM); // to the PC, through comm
    const std::vector<uint8_t> answer = {RONNY_HDR_TAPE_REFERENCE, 150};
    EXPECT_EQ(hw.sent[0].bytes, answer);
    EXPECT_EQ(unit.counters.calibrations, 1u);
}

TEST_F(SensorUnitTest, OtherFramesAreIgnoredAndCounted)
{
    uint8_t forward[RONNY_LEN_DRIVE_FORWARD];
    ronny_pack_drive_forward(forward, sizeof forward);
    sensor_unit_bus_frame(&unit, forward, sizeof forward, 0);
    const uint8_t truncated_calibrate[2] = {RONNY_HDR_CALIBRATE_TAPE_SENSOR, 0};
    sensor_unit_bus_frame(&unit, truncated_calibrate, 2, 0);
    sensor_unit_bus_frame(&unit, nullptr, 0, 0);
    EXPECT_TRUE(hw.sent.empty());
    EXPECT_EQ(hw.duties.size(), 1u);
    EXPECT_EQ(unit.counters.frames_ignored, 3u);
}

} // namespace
