#include "tests/support/robot_calibration.hpp"

#include <cmath>
#include <stdexcept>

#include "sim/robot_profile_file.hpp"

extern "C" {
#include "core/sensor/odometry.h"
#include "protocol/ronny_protocol.h"
}

namespace ronny::test {

sim::RobotProfile loadRobotProfile(const std::string &path)
{
    const auto read = sim::readRobotProfileFile(path);
    if (!read.profile)
        throw std::runtime_error(read.problems.empty() ? path : sim::describe(read.problems.front(), path));
    return *read.profile;
}

std::vector<CalibrationWrite> trueCalibration(const sim::RobotProfile &robot)
{
    const auto sensor = [](ronny_sensor_calibration_field field, double value) {
        return CalibrationWrite{RONNY_MODULE_SENSOR, static_cast<uint8_t>(field), static_cast<int16_t>(std::lround(value))};
    };
    const double meanMmPerTick = (robot.mmPerTick[0] + robot.mmPerTick[1]) / 2.0;
    return {
        // A tick of one wheel moves the centre half its travel.
        sensor(RONNY_SENSOR_CAL_DISTANCE_PER_TICK, meanMmPerTick / 2.0 * 256.0),
        sensor(RONNY_SENSOR_CAL_ROTATION_PER_TICK, ODOMETRY_ROTATION_PER_TICK_256 * robot.degreesPerRotationUnit),
        sensor(RONNY_SENSOR_CAL_RIGHT_FRONT_ON_ADC3, robot.rightFrontOnAdc3 ? 1 : 0),
        sensor(RONNY_SENSOR_CAL_ENCODERS_CROSSED, robot.encodersCrossed ? 1 : 0),
        {RONNY_MODULE_CONTROL, RONNY_CONTROL_CAL_START_PRESSED_LEVEL, static_cast<int16_t>(robot.startPressedHigh ? 1 : 0)},
    };
}

std::vector<uint8_t> calibrationFrames(const std::vector<CalibrationWrite> &writes)
{
    std::vector<uint8_t> bytes;
    for (const CalibrationWrite &write : writes) {
        uint8_t frame[8];
        const size_t length = write.unit == RONNY_MODULE_CONTROL
                                  ? ronny_pack_write_control_calibration(frame, sizeof frame, write.field, write.value)
                                  : ronny_pack_write_sensor_calibration(frame, sizeof frame, write.field, write.value);
        bytes.insert(bytes.end(), frame, frame + length);
    }
    return bytes;
}

CalibrationReadBacks::CalibrationReadBacks() { ronny_decoder_init(&decoder_, RONNY_DIALECT_STANDARD); }

void CalibrationReadBacks::take(void *context, const ronny_event *event)
{
    if (event->kind != RONNY_EVENT_MESSAGE)
        return;
    const ronny_message &m = event->message;
    if (m.id != RONNY_MSG_CONTROL_CALIBRATION && m.id != RONNY_MSG_SENSOR_CALIBRATION)
        return;
    const uint8_t unit = m.id == RONNY_MSG_CONTROL_CALIBRATION ? RONNY_MODULE_CONTROL : RONNY_MODULE_SENSOR;
    static_cast<CalibrationReadBacks *>(context)->last_[{unit, m.u.calibration.field}] = {m.u.calibration.status,
                                                                                         m.u.calibration.value};
}

void CalibrationReadBacks::feed(const std::vector<uint8_t> &pcBytes)
{
    ronny_decoder_feed(&decoder_, pcBytes.data(), pcBytes.size(), &CalibrationReadBacks::take, this);
}

std::string CalibrationReadBacks::unconfirmed(const std::vector<CalibrationWrite> &writes) const
{
    for (const CalibrationWrite &write : writes) {
        const char *name = write.unit == RONNY_MODULE_CONTROL ? ronny_control_calibration_field_name(write.field)
                                                              : ronny_sensor_calibration_field_name(write.field);
        const auto found = last_.find({write.unit, write.field});
        if (found == last_.end())
            return std::string(name) + ": no read-back";
        if (found->second.status != RONNY_CALIBRATION_OK || found->second.value != write.value)
            return std::string(name) + ": read back status " + std::to_string(found->second.status) + ", value " +
                   std::to_string(found->second.value) + " (wrote " + std::to_string(write.value) + ")";
    }
    return {};
}

bool CalibrationReadBacks::answered(const CalibrationWrite &write) const
{
    return last_.count({write.unit, write.field}) > 0;
}

std::vector<uint8_t> PacedCalibration::step(const std::vector<uint8_t> &pcBytes)
{
    readBacks_.feed(pcBytes);
    if (next_ == writes_.size() || (next_ > 0 && !readBacks_.answered(writes_[next_ - 1])))
        return {};
    return calibrationFrames({writes_[next_++]});
}

} // namespace ronny::test
