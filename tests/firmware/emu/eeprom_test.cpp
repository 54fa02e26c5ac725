// The project's images on the emulated chips with their EEPROMs in files:
// what the PC writes over the serial line is in the file, and an emulator
// started again on the same folder reads it back unchanged. A blank
// EEPROM is told to the PC at power-on; a file that is no EEPROM image
// stops the emulator with a clear message and is left as it was.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "tests/firmware/emu/emu_test_support.hpp"

extern "C" {
#include "protocol/ronny_protocol.h"
}

namespace ronny::emu::test {
namespace {


std::string freshFolder(const std::string &name)
{
    const std::string folder = workPath(name);
    std::filesystem::remove_all(folder);
    std::filesystem::create_directories(folder);
    return folder;
}

// The robot in manual mode (it stands still) with its EEPROMs in `folder`.
std::unique_ptr<EmulatedRobot> robotWithEepromsIn(const std::string &folder)
{
    EmulatorOptions options;
    options.mode = SwitchPosition::Manual;
    options.world.irNoiseScale = 0.0;
    options.eepromDir = folder;
    return std::make_unique<EmulatedRobot>(loadTestMaze("01-straight.txt"), projectImages(), options);
}

// Runs `ms` and returns the calibration read-backs the PC received meanwhile.
std::vector<ronny_message> eepromReadBacksDuring(EmulatedRobot &robot, SimTime ms)
{
    robot.runUntil(robot.now() + ms * sim::kMillisecond);
    EXPECT_FALSE(robot.crash()) << robot.crash()->describe();
    std::vector<ronny_message> out;
    ronny_decoder decoder;
    ronny_decoder_init(&decoder, RONNY_DIALECT_STANDARD);
    const std::vector<uint8_t> bytes = robot.pcRead();
    ronny_decoder_feed(
        &decoder, bytes.data(), bytes.size(),
        [](void *context, const ronny_event *event) {
            if (event->kind == RONNY_EVENT_MESSAGE && (event->message.id == RONNY_MSG_CONTROL_CALIBRATION ||
                                                       event->message.id == RONNY_MSG_SENSOR_CALIBRATION))
                static_cast<std::vector<ronny_message> *>(context)->push_back(event->message);
        },
        &out);
    return out;
}

std::vector<uint8_t> frameOf(size_t (*pack)(uint8_t *, size_t, uint8_t, int16_t), uint8_t field, int16_t value)
{
    uint8_t frame[RONNY_MAX_FRAME];
    const size_t n = pack(frame, sizeof frame, field, value);
    return std::vector<uint8_t>(frame, frame + n);
}

const ronny_message *findReadBack(const std::vector<ronny_message> &messages, uint8_t id, uint8_t field)
{
    for (const ronny_message &m : messages)
        if (m.id == id && m.u.calibration.field == field)
            return &m;
    return nullptr;
}

TEST(EmulatedEeprom, AWrittenCalibrationIsReadBackAfterARestart)
{
    const std::string folder = freshFolder("eeprom_restart");
    {
        auto robot = robotWithEepromsIn(folder);
        // Power-on with blank EEPROMs: each unit says so.
        const auto atPowerOn = eepromReadBacksDuring(*robot, 300);
        const ronny_message *control = findReadBack(atPowerOn, RONNY_MSG_CONTROL_CALIBRATION, RONNY_CALIBRATION_BLOCK_FIELD);
        const ronny_message *sensor = findReadBack(atPowerOn, RONNY_MSG_SENSOR_CALIBRATION, RONNY_CALIBRATION_BLOCK_FIELD);
        ASSERT_NE(control, nullptr);
        ASSERT_NE(sensor, nullptr);
        EXPECT_EQ(control->u.calibration.status, RONNY_CALIBRATION_BLANK);
        EXPECT_EQ(sensor->u.calibration.status, RONNY_CALIBRATION_BLANK);

        robot->pcWrite(frameOf(ronny_pack_write_control_calibration, RONNY_CONTROL_CAL_ROTATION_UNITS_PER_DEGREE, 298));
        robot->pcWrite(frameOf(ronny_pack_write_sensor_calibration, RONNY_SENSOR_CAL_IR_FRONT_OFFSET, -17));
        const auto replies = eepromReadBacksDuring(*robot, 300);
        const ronny_message *rotation =
            findReadBack(replies, RONNY_MSG_CONTROL_CALIBRATION, RONNY_CONTROL_CAL_ROTATION_UNITS_PER_DEGREE);
        const ronny_message *offset = findReadBack(replies, RONNY_MSG_SENSOR_CALIBRATION, RONNY_SENSOR_CAL_IR_FRONT_OFFSET);
        ASSERT_NE(rotation, nullptr);
        ASSERT_NE(offset, nullptr);
        EXPECT_EQ(rotation->u.calibration.status, RONNY_CALIBRATION_OK);
        EXPECT_EQ(rotation->u.calibration.value, 298);
        EXPECT_EQ(offset->u.calibration.status, RONNY_CALIBRATION_OK);
        EXPECT_EQ(offset->u.calibration.value, -17);
        EXPECT_GT(robot->peripherals(Unit::Control).eeprom.writes(), 0u);
        EXPECT_EQ(robot->peripherals(Unit::Comm).eeprom.writes(), 0u);
    }
    // The block in the control unit's file, as docs/firmware.md lays it out.
    std::ifstream file(folder + "/control.eeprom", std::ios::binary);
    const std::vector<uint8_t> bytes((std::istreambuf_iterator<char>(file)), std::istreambuf_iterator<char>());
    ASSERT_EQ(bytes.size(), 4096u);
    EXPECT_EQ(bytes[0], 1);
    EXPECT_EQ(bytes[1], RONNY_CONTROL_CAL_COUNT);
    EXPECT_EQ(bytes[2], 0x01);
    EXPECT_EQ(bytes[3], 0x2A);

    auto restarted = robotWithEepromsIn(folder);
    const auto quiet = eepromReadBacksDuring(*restarted, 300);
    EXPECT_TRUE(quiet.empty()) << "valid blocks are not announced";
    restarted->pcWrite(std::vector<uint8_t>{RONNY_HDR_REQUEST_CONTROL_CALIBRATION, RONNY_HDR_REQUEST_SENSOR_CALIBRATION});
    const auto all = eepromReadBacksDuring(*restarted, 1000); // the sensor unit: one per 40 ms round
    const ronny_message *rotation = findReadBack(all, RONNY_MSG_CONTROL_CALIBRATION, RONNY_CONTROL_CAL_ROTATION_UNITS_PER_DEGREE);
    const ronny_message *offset = findReadBack(all, RONNY_MSG_SENSOR_CALIBRATION, RONNY_SENSOR_CAL_IR_FRONT_OFFSET);
    const ronny_message *trim = findReadBack(all, RONNY_MSG_CONTROL_CALIBRATION, RONNY_CONTROL_CAL_MOTOR_TRIM);
    ASSERT_NE(rotation, nullptr);
    ASSERT_NE(offset, nullptr);
    ASSERT_NE(trim, nullptr);
    EXPECT_EQ(rotation->u.calibration.value, 298);
    EXPECT_EQ(rotation->u.calibration.status, RONNY_CALIBRATION_OK);
    EXPECT_EQ(offset->u.calibration.value, -17);
    EXPECT_EQ(trim->u.calibration.value, 4) << "the default, stored with the block";
    std::string seen;
    for (const ronny_message &m : all)
        seen += (m.id == RONNY_MSG_CONTROL_CALIBRATION ? " c" : " s") + std::to_string(m.u.calibration.field);
    EXPECT_EQ(all.size(), RONNY_CONTROL_CAL_COUNT + 1u + RONNY_SENSOR_CAL_COUNT + 1u) << seen;
}

TEST(EmulatedEeprom, AFileThatIsNoEepromImageStopsTheEmulatorAndIsKept)
{
    const std::string folder = freshFolder("eeprom_short");
    {
        std::ofstream(folder + "/sensor.eeprom", std::ios::binary) << "not an EEPROM";
    }
    try {
        robotWithEepromsIn(folder);
        FAIL() << "a 13-byte EEPROM file was taken";
    } catch (const std::runtime_error &error) {
        EXPECT_NE(std::string(error.what()).find("sensor.eeprom"), std::string::npos) << error.what();
        EXPECT_NE(std::string(error.what()).find("13 bytes"), std::string::npos) << error.what();
    }
    EXPECT_EQ(std::filesystem::file_size(folder + "/sensor.eeprom"), 13u);
    EXPECT_FALSE(std::filesystem::exists(folder + "/control.eeprom"));
}

} // namespace
} // namespace ronny::emu::test
