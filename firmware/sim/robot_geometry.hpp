// The simulated robot's body (2015 system section 1) and where its sensors
// sit.
// Distances in millimetres in the robot's own frame: +forward, +left.
#ifndef RONNY_SIM_ROBOT_GEOMETRY_HPP
#define RONNY_SIM_ROBOT_GEOMETRY_HPP

extern "C" {
#include "core/sensor/odometry.h"
}

namespace ronny::sim {

constexpr double kBodyDiameterMm = 127.0;
constexpr double kBodyRadiusMm = kBodyDiameterMm / 2.0;
constexpr double kPi = 3.14159265358979323846;
constexpr int kTicksPerWheelRevolution = ODOMETRY_TICKS_PER_REVOLUTION; // 3 per motor turn, 50:1

// The wheels are the ones the sensor unit's odometry scales describe (the
// 2015 figures): a tick of one wheel moves the centre 90/256 mm, so the
// wheel itself rolls 180/256 mm (an effective 33.6 mm wheel; nominal 32 mm),
// and turns the robot 165/256 degree, which puts the wheels 62.5 mm apart.
constexpr double kMmPerTick = 2.0 * ODOMETRY_DISTANCE_PER_TICK_256 / 256.0;
constexpr double kWheelCircumferenceMm = kMmPerTick * kTicksPerWheelRevolution;
constexpr double kWheelTrackMm =
    kMmPerTick / (ODOMETRY_ROTATION_PER_TICK_256 / 256.0 * kPi / 180.0);

// 625 rpm at 6 V: about 1.1 m/s at full PWM.
constexpr double kTopSpeedMmPerS = 625.0 / 60.0 * kWheelCircumferenceMm;
constexpr int kPwmFull = 255;
// Time constant of the first-order lag from PWM to wheel speed.
constexpr double kMotorTimeConstantS = 0.04;

// A sensor's mounting: its face's position and its viewing direction
// (radians, 0 = straight ahead, +pi/2 = to the left).
struct SensorMount {
    double forwardMm;
    double leftMm;
    double angle;
};

// The side sensors' faces sit 60 mm from the centre line, so a robot centred
// in a 400 mm corridor reads 140 mm on each side: the distance the regulator
// of 2015 system section 3 assumes. Front and rear pairs are 45 mm ahead of and
// behind the axle. The front sensor sits high, 30 mm behind the axle, looking
// forward over the package, so a wall ahead of a square's centre reads
// 230 mm (inside its 148-891 mm range): the geometry control_unit.h assumes.
constexpr SensorMount kIrMounts[5] = {
    {-45.0, 60.0, kPi / 2},  // left rear (sensor order of message 0x40)
    {45.0, 60.0, kPi / 2},   // left front
    {45.0, -60.0, -kPi / 2}, // right front
    {-45.0, -60.0, -kPi / 2},// right rear
    {-30.0, 0.0, 0.0},       // front (long range)
};

// The reflectance sensor under the body, at the axle.
constexpr double kReflectanceForwardMm = 0.0;

// Where the claw holds the package, ahead of the axle.
constexpr double kClawForwardMm = 90.0;

} // namespace ronny::sim

#endif
