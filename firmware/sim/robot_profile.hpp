// A robot profile: the facts of one physical robot that the world of the
// simulator and the emulator takes from a file (docs/robot-profiles.md)
// rather than from the drawings: how far it really turns per rotation unit
// the firmware counts, how its motors coast and differ, how far a wheel
// rolls per encoder tick, how each IR sensor departs from the nominal
// curve, and how its harness is wired. The default is the nominal robot
// (resources/robots/nominal.txt), exactly the world as it was before
// profiles: the firmware's own assumptions.
#ifndef RONNY_SIM_ROBOT_PROFILE_HPP
#define RONNY_SIM_ROBOT_PROFILE_HPP

#include <array>
#include <string>

#include "sim/robot_geometry.hpp"

extern "C" {
#include "core/sensor/quadrature.h"
#include "protocol/ronny_protocol.h"
}

namespace ronny::sim {

enum class Wheel { Left = 0, Right = 1 };

// Where the IR sensor's output voltage sits on the nominal curve: at true
// distance d the sensor gives the nominal curve's voltage for
// offsetMm + scale * d (a sensor that reads 5 % far has scale 1.05).
struct IrSpread {
    double offsetMm = 0.0;
    double scale = 1.0;
};

struct RobotProfile {
    std::string name = "nominal";

    // True degrees the body turns per rotation unit the sensor unit counts
    // (0x41's rotation; nominally 1.0: 165/256 unit per tick on a 62.5 mm
    // track). The world places the wheels' contact points to match.
    double degreesPerRotationUnit = 1.0;
    // The first-order lag from PWM to wheel speed: a freely coasting motor
    // loses 63 % of its speed in this time.
    double motorLagS = kMotorTimeConstantS;
    // Relative speed difference of the motors at equal PWM (positive: left
    // faster): the left motor runs mismatch/2 faster, the right one
    // mismatch/2 slower. The nominal robot's right motor is 3 % stronger:
    // the imbalance the firmware's default trim (+4: left +2 / right -2 at
    // PWM 135, what the 2015 robot drove with) makes up for.
    double motorMismatch = -0.03;
    // How far each wheel rolls per encoder tick (its size).
    std::array<double, 2> mmPerTick = {kMmPerTick, kMmPerTick};
    // Each IR sensor's departure from the nominal curve, in 0x40 order.
    std::array<IrSpread, RONNY_IR_COUNT> irSpread{};

    // ---- Wiring facts (docs/bring-up.md's three facts).
    // The right front sensor on ADC3 and the right rear one on ADC2 (the
    // nominal harness: right front on ADC2, IR sensor n on ADC n-1).
    bool rightFrontOnAdc3 = false;
    // The encoder pair crossed: the WHEEL_ENC_L connector's encoder turns
    // with the right wheel (the 2015 harness).
    bool encodersCrossed = true;
    // The start button's pin level while pressed (the 2015 code: low).
    bool startPressedHigh = false;

    // ---- What the world derives from the above.
    double mmPerTickOf(Wheel wheel) const { return mmPerTick[static_cast<size_t>(wheel)]; }
    // The distance between the wheels' contact points.
    double wheelTrackMm() const;
    // Wheel speed at full PWM (625 rpm at 6 V) before the mismatch.
    double topSpeedMmPerS(Wheel wheel) const;
    // The encoder connector the wheel's encoder is plugged into.
    sensor_encoder encoderOf(Wheel wheel) const;
    // The sensor unit's ADC channel that carries the sensor's voltage.
    int adcChannelOf(ronny_ir_sensor sensor) const;
};

} // namespace ronny::sim

#endif
