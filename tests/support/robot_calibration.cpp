#include "tests/support/robot_calibration.hpp"

#include <cmath>
#include <stdexcept>

#include "sim/robot_profile_file.hpp"

extern "C" {
#include "core/sensor/odometry.h"
#include "protocol/ronny_protocol.h"
}

namespace ronny::test {

using bringup::CalUnit;

sim::RobotProfile loadRobotProfile(const std::string &path)
{
    const auto read = sim::readRobotProfileFile(path);
    if (!read.profile)
        throw std::runtime_error(read.problems.empty() ? path : sim::describe(read.problems.front(), path));
    return *read.profile;
}

bringup::CalibrationSet trueCalibration(const sim::RobotProfile &robot)
{
    bringup::CalibrationSet set;
    const auto sensor = [&](ronny_sensor_calibration_field field, double value) {
        set.set(CalUnit::Sensor, field, static_cast<int>(std::lround(value)));
    };
    const double meanMmPerTick = (robot.mmPerTick[0] + robot.mmPerTick[1]) / 2.0;
    // A tick of one wheel moves the centre half its travel.
    sensor(RONNY_SENSOR_CAL_DISTANCE_PER_TICK, meanMmPerTick / 2.0 * 256.0);
    sensor(RONNY_SENSOR_CAL_ROTATION_PER_TICK, ODOMETRY_ROTATION_PER_TICK_256 * robot.degreesPerRotationUnit);
    sensor(RONNY_SENSOR_CAL_RIGHT_FRONT_ON_ADC3, robot.rightFrontOnAdc3 ? 1 : 0);
    sensor(RONNY_SENSOR_CAL_ENCODERS_CROSSED, robot.encodersCrossed ? 1 : 0);
    set.set(CalUnit::Control, RONNY_CONTROL_CAL_START_PRESSED_LEVEL, robot.startPressedHigh ? 1 : 0);
    return set;
}

std::vector<uint8_t> PacedCalibration::step(const std::vector<uint8_t> &pcBytes)
{
    for (const auto &event : decoder_.feed(pcBytes))
        if (!event.isError)
            if (const auto readBack = bringup::readBackOf(event.message))
                write_.onReadBack(*readBack);
    if (const auto frame = write_.nextFrame())
        return *frame;
    return {};
}

std::string PacedCalibration::unconfirmed() const
{
    if (!write_.mismatches().empty())
        return bringup::describe(write_.mismatches().front());
    if (!write_.finished())
        return std::to_string(write_.fieldTotal() - write_.writtenCount()) + " of " +
               std::to_string(write_.fieldTotal()) + " fields not written" +
               (write_.awaiting() ? ", one awaiting its read-back" : "");
    return {};
}

} // namespace ronny::test
