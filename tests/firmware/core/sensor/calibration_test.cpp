// The sensor unit's calibration as the PC and the robot see it: the 0x71
// read-backs for a blank EEPROM, a write (0xD2) and a request (0xD3), and
// how each calibrated fact changes the 0x40 and 0x41 the unit sends.
#include <gtest/gtest.h>

#include <vector>

#include "core/calibration/calibration_memory.h"
#include "core/sensor/sensor_calibration.h"
#include "core/sensor/sensor_unit.h"

namespace {

struct Sent {
    std::vector<uint8_t> bytes;
};

class SensorCalibration : public ::testing::Test {
protected:
    void SetUp() override
    {
        calibration_memory_erase(&eeprom);
        powerOn();
    }
    void powerOn()
    {
        sent.clear();
        sensor_unit_outputs outputs{this, &SensorCalibration::busSend, &SensorCalibration::setReference};
        sensor_unit_init(&unit, &outputs, 0);
        const calibration_eeprom port = calibration_memory_port(&eeprom);
        sensor_unit_attach_eeprom(&unit, &port);
    }
    static int busSend(void *context, uint8_t, const uint8_t *frame, uint8_t length)
    {
        static_cast<SensorCalibration *>(context)->sent.push_back({std::vector<uint8_t>(frame, frame + length)});
        return 1;
    }
    static void setReference(void *context, uint8_t duty) { static_cast<SensorCalibration *>(context)->duty = duty; }

    void write(uint8_t field, int16_t value)
    {
        uint8_t frame[RONNY_MAX_FRAME];
        const size_t n = ronny_pack_write_sensor_calibration(frame, sizeof frame, field, value);
        sensor_unit_bus_frame(&unit, frame, static_cast<uint8_t>(n), now);
    }
    std::vector<ronny_message> messages(ronny_msg_id id) const
    {
        std::vector<ronny_message> out;
        for (const Sent &s : sent) {
            ronny_message m{};
            if (ronny_unpack(RONNY_DIALECT_STANDARD, s.bytes.data(), s.bytes.size(), &m) && m.id == id)
                out.push_back(m);
        }
        return out;
    }
    // Three rounds of the same ADC values: the two-sample mean is settled.
    ronny_message readings(const sensor_samples &samples)
    {
        sent.clear();
        for (int i = 0; i < 3; ++i) {
            sensor_unit_samples(&unit, &samples, now);
            now += 40;
        }
        return messages(RONNY_MSG_SENSOR_READINGS).back();
    }
    // Five forward ticks of one encoder connector: one 0x41.
    ronny_message ticks(sensor_encoder encoder)
    {
        sent.clear();
        for (int i = 0; i < 5; ++i)
            sensor_unit_encoder_edge(&unit, encoder, 1, encoder == SENSOR_ENCODER_L ? 0 : 1, now); // forward (quadrature.h)
        const auto odometry = messages(RONNY_MSG_ODOMETRY);
        EXPECT_EQ(odometry.size(), 1u);
        return odometry.empty() ? ronny_message{} : odometry.back();
    }

    calibration_memory eeprom{};
    sensor_unit unit{};
    std::vector<Sent> sent;
    uint8_t duty = 0;
    uint32_t now = 0;
};

TEST_F(SensorCalibration, ABlankEepromIsToldToThePcAtPowerOn)
{
    const auto replies = messages(RONNY_MSG_SENSOR_CALIBRATION);
    ASSERT_EQ(replies.size(), 1u);
    EXPECT_EQ(replies[0].u.calibration.status, RONNY_CALIBRATION_BLANK);
    EXPECT_EQ(replies[0].u.calibration.field, RONNY_CALIBRATION_BLOCK_FIELD);
    EXPECT_EQ(replies[0].u.calibration.value, int16_t(RONNY_SENSOR_CAL_COUNT));
}

TEST_F(SensorCalibration, AWriteIsReadBackAndKeptOverARestart)
{
    sent.clear();
    write(RONNY_SENSOR_CAL_IR_FRONT_SCALE, 1100);
    auto replies = messages(RONNY_MSG_SENSOR_CALIBRATION);
    ASSERT_EQ(replies.size(), 1u);
    EXPECT_EQ(replies[0].u.calibration.status, RONNY_CALIBRATION_OK);
    EXPECT_EQ(replies[0].u.calibration.field, RONNY_SENSOR_CAL_IR_FRONT_SCALE);
    EXPECT_EQ(replies[0].u.calibration.value, 1100);
    powerOn();
    EXPECT_TRUE(messages(RONNY_MSG_SENSOR_CALIBRATION).empty());
    uint8_t request = RONNY_HDR_REQUEST_SENSOR_CALIBRATION;
    sensor_unit_bus_frame(&unit, &request, 1, now);
    const sensor_samples idle{{300, 300, 300, 300, 300}, 0};
    for (unsigned round = 0; round < RONNY_SENSOR_CAL_COUNT; ++round) { // one read-back per round after the first
        sensor_unit_samples(&unit, &idle, now);
        now += 40;
    }
    replies = messages(RONNY_MSG_SENSOR_CALIBRATION);
    ASSERT_EQ(replies.size(), RONNY_SENSOR_CAL_COUNT + 1u);
    EXPECT_EQ(replies[RONNY_SENSOR_CAL_IR_FRONT_SCALE].u.calibration.value, 1100);
    EXPECT_EQ(replies[RONNY_SENSOR_CAL_DISTANCE_PER_TICK].u.calibration.value, 90);
    EXPECT_EQ(replies[RONNY_SENSOR_CAL_ENCODERS_CROSSED].u.calibration.value, 1);
}

TEST_F(SensorCalibration, SwappedAdcOrderSwapsWhichReadingIsTheRightFront)
{
    // ADC2 sees a hand at about 100 mm, ADC3 a wall at about 250 mm.
    const sensor_samples hand{{300, 300, 420, 230, 300}, 0};
    const ronny_message wiredAsDrawn = readings(hand);
    EXPECT_EQ(wiredAsDrawn.u.distances_mm[RONNY_IR_RIGHT_FRONT], ir_distance_mm(IR_MODEL_SHORT, 420));
    EXPECT_EQ(wiredAsDrawn.u.distances_mm[RONNY_IR_RIGHT_REAR], ir_distance_mm(IR_MODEL_SHORT, 230));
    write(RONNY_SENSOR_CAL_RIGHT_FRONT_ON_ADC3, 1);
    const ronny_message swapped = readings(hand);
    EXPECT_EQ(swapped.u.distances_mm[RONNY_IR_RIGHT_FRONT], ir_distance_mm(IR_MODEL_SHORT, 230));
    EXPECT_EQ(swapped.u.distances_mm[RONNY_IR_RIGHT_REAR], ir_distance_mm(IR_MODEL_SHORT, 420));
    EXPECT_EQ(swapped.u.distances_mm[RONNY_IR_LEFT_REAR], wiredAsDrawn.u.distances_mm[RONNY_IR_LEFT_REAR]);
}

TEST_F(SensorCalibration, AnIrSensorsScaleAndOffsetMoveItOnTheCurve)
{
    const sensor_samples wall{{300, 300, 300, 300, 300}, 0};
    write(RONNY_SENSOR_CAL_IR_LEFT_FRONT_SCALE, 1126); // 1.1: an output 10 % weak
    write(RONNY_SENSOR_CAL_IR_FRONT_OFFSET, -20);
    const ronny_message m = readings(wall);
    EXPECT_EQ(m.u.distances_mm[RONNY_IR_LEFT_FRONT], ir_distance_mm(IR_MODEL_SHORT, 330)); // 300 * 1.0996, rounded
    EXPECT_EQ(m.u.distances_mm[RONNY_IR_FRONT], ir_distance_mm(IR_MODEL_LONG, 280));
    EXPECT_EQ(m.u.distances_mm[RONNY_IR_LEFT_REAR], ir_distance_mm(IR_MODEL_SHORT, 300));
}

TEST_F(SensorCalibration, TheEncoderCrossingDecidesWhichWheelAConnectorIs)
{
    // Nominal harness: WHEEL_ENC_L is the right wheel; forward turns left (+).
    EXPECT_GT(ticks(SENSOR_ENCODER_L).u.odometry.rotation_deg, 0);
    write(RONNY_SENSOR_CAL_ENCODERS_CROSSED, 0);
    EXPECT_LT(ticks(SENSOR_ENCODER_L).u.odometry.rotation_deg, 0);
}

TEST_F(SensorCalibration, TheDistancePerTickScalesTheOdometry)
{
    const int nominal = ticks(SENSOR_ENCODER_R).u.odometry.distance_mm + 0;
    write(RONNY_SENSOR_CAL_DISTANCE_PER_TICK, 180);
    int total = 0;
    for (int i = 0; i < 4; ++i) {
        const ronny_message m = ticks(SENSOR_ENCODER_R);
        total += m.u.odometry.distance_mm;
    }
    // 5 ticks at 90/256 mm: 1 mm (0.76 carried); then 20 at 180/256 mm: 14.8 mm with the carry.
    EXPECT_EQ(nominal, 1);
    EXPECT_EQ(total, (450 - 256 + 20 * 180) / 256);
}

TEST_F(SensorCalibration, TheRotationPerTickScalesTheReportedTurn)
{
    // WHEEL_ENC_R is the left wheel (the crossed harness): its forward
    // ticks turn the robot clockwise, negative in 0x41. 5 ticks at 165/256
    // degree are -3.22: -4 whole degrees sent, +0.78 carried (rounded
    // down). Written 141 (a robot turning 0.857 of the nominal one), the
    // next 20 ticks: 0.78 - 20 * 141/256 = -10.24, so -11 with the carry.
    const int nominal = ticks(SENSOR_ENCODER_R).u.odometry.rotation_deg;
    write(RONNY_SENSOR_CAL_ROTATION_PER_TICK, 141);
    int total = 0;
    for (int i = 0; i < 4; ++i)
        total += ticks(SENSOR_ENCODER_R).u.odometry.rotation_deg;
    EXPECT_EQ(nominal, -4);
    EXPECT_EQ(total, -11);
}

TEST_F(SensorCalibration, TheTapeThresholdPlacesTheReference)
{
    const sensor_samples floor{{300, 300, 300, 300, 300}, 200}; // reading 50
    readings(floor);
    EXPECT_EQ(duty, 50 + (255 - 50) / 2); // the power-on calibration, halfway
    write(RONNY_SENSOR_CAL_TAPE_THRESHOLD, 64);
    uint8_t calibrate = RONNY_HDR_CALIBRATE_TAPE_SENSOR;
    sensor_unit_bus_frame(&unit, &calibrate, 1, now);
    EXPECT_EQ(duty, 50 + (255 - 50) / 4); // a quarter of the way to 5 V
}

} // namespace
