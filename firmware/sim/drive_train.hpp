// The two DC motors and wheels: PWM in, wheel speed out through a
// first-order lag, and the optical encoders' quadrature signals.
#ifndef RONNY_SIM_DRIVE_TRAIN_HPP
#define RONNY_SIM_DRIVE_TRAIN_HPP

#include <vector>

#include "sim/lag_blend.hpp"
#include "sim/robot_profile.hpp"

namespace ronny::sim {

// One rising edge of an encoder's channel A (150 per wheel revolution), the
// interrupt the sensor unit counts, on the connector the robot's harness
// plugs that wheel's encoder into (the profile's encodersCrossed: crossed on
// the 2015 robot, so the left wheel's encoder reaches WHEEL_ENC_R, as
// encoder_wiring.h assumes). Channel B's level
// right after it tells the direction: the two encoders face each other, so
// driving forward B is low at a rising edge of A on WHEEL_ENC_L and high on
// WHEEL_ENC_R, as the 2015 code counts them (firmware quadrature.h).
struct EncoderEdge {
    Wheel wheel;              // the truth, for tests
    sensor_encoder connector; // where the edge reaches the sensor unit
    bool forward;             // the truth, for tests
    bool channelA;            // always high: a rising edge
    bool channelB;
};

EncoderEdge risingEdge(Wheel wheel, sensor_encoder connector, bool forward);

class DriveTrain {
public:
    // The profile's motors, wheels and encoder harness.
    explicit DriveTrain(const RobotProfile &profile);
    // The nominal robot with another mismatch (RobotProfile::motorMismatch).
    explicit DriveTrain(double mismatch);

    // pwm in -255..255 (sign = direction pin); values beyond are clamped.
    void setPwm(Wheel wheel, int pwm);
    int pwm(Wheel wheel) const { return pwm_[index(wheel)]; }

    // Advances the motors' speeds by dt (the wheels turn in roll()).
    void accelerate(double dtS);
    double speedMmPerS(Wheel wheel) const { return speed_[index(wheel)]; }

    // Turns the wheels by the distances they rolled, appending encoder edges.
    void roll(double leftMm, double rightMm, std::vector<EncoderEdge> &edges);
    // Stops both wheels at once (a collision).
    void stall();

    double travelledMm(Wheel wheel) const { return travelled_[index(wheel)]; }

private:
    static int index(Wheel wheel) { return static_cast<int>(wheel); }
    void rollOne(Wheel wheel, double mm, std::vector<EncoderEdge> &edges);

    double topSpeed_[2]; // at full PWM, the mismatch included
    double mmPerTick_[2];
    sensor_encoder connector_[2];
    LagBlend motorLag_;
    int pwm_[2] = {0, 0};
    double speed_[2] = {0.0, 0.0};
    double travelled_[2] = {0.0, 0.0}; // signed, since the start
    double ticks_[2] = {0.0, 0.0};     // travelled_ / mmPerTick_
};

} // namespace ronny::sim

#endif
