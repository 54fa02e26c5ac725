#include "sim/robot_profile.hpp"

namespace ronny::sim {

double RobotProfile::wheelTrackMm() const
{
    // One wheel's tick turns the body mmPerTick / track radians; the
    // sensor unit counts that as ODOMETRY_ROTATION_PER_TICK_256 / 256
    // units, each degreesPerRotationUnit true degrees. (Same order of
    // operations as kWheelTrackMm, so the nominal track is bit for bit.)
    const double meanMmPerTick = (mmPerTick[0] + mmPerTick[1]) / 2.0;
    return meanMmPerTick / (degreesPerRotationUnit * ODOMETRY_ROTATION_PER_TICK_256 / 256.0 * kPi / 180.0);
}

double RobotProfile::topSpeedMmPerS(Wheel wheel) const
{
    return 625.0 / 60.0 * (mmPerTickOf(wheel) * kTicksPerWheelRevolution);
}

sensor_encoder RobotProfile::encoderOf(Wheel wheel) const
{
    const bool leftWheel = wheel == Wheel::Left;
    return leftWheel != encodersCrossed ? SENSOR_ENCODER_L : SENSOR_ENCODER_R;
}

int RobotProfile::adcChannelOf(ronny_ir_sensor sensor) const
{
    if (rightFrontOnAdc3 && sensor == RONNY_IR_RIGHT_FRONT)
        return RONNY_IR_RIGHT_REAR;
    if (rightFrontOnAdc3 && sensor == RONNY_IR_RIGHT_REAR)
        return RONNY_IR_RIGHT_FRONT;
    return static_cast<int>(sensor); // IR sensor n on ADC n-1, in 0x40 order
}

} // namespace ronny::sim
