#include "sim/drive_train.hpp"

#include <algorithm>
#include <cmath>


namespace ronny::sim {

EncoderEdge risingEdge(Wheel wheel, sensor_encoder connector, bool forward)
{
    const bool mirrored = connector == SENSOR_ENCODER_R;
    return {wheel, connector, forward, true, forward == mirrored};
}

namespace {
RobotProfile nominalWithMismatch(double mismatch)
{
    RobotProfile profile;
    profile.motorMismatch = mismatch;
    return profile;
}
} // namespace

DriveTrain::DriveTrain(const RobotProfile &profile)
    : topSpeed_{profile.topSpeedMmPerS(Wheel::Left) * (1.0 + profile.motorMismatch / 2.0),
                profile.topSpeedMmPerS(Wheel::Right) * (1.0 - profile.motorMismatch / 2.0)},
      mmPerTick_{profile.mmPerTickOf(Wheel::Left), profile.mmPerTickOf(Wheel::Right)},
      connector_{profile.encoderOf(Wheel::Left), profile.encoderOf(Wheel::Right)}, motorLag_(profile.motorLagS)
{
}

DriveTrain::DriveTrain(double mismatch) : DriveTrain(nominalWithMismatch(mismatch)) {}

void DriveTrain::setPwm(Wheel wheel, int pwm) { pwm_[index(wheel)] = std::clamp(pwm, -kPwmFull, kPwmFull); }

void DriveTrain::accelerate(double dtS)
{
    const double blend = motorLag_.forStep(dtS);
    for (int i = 0; i < 2; ++i) {
        const double target = topSpeed_[i] * pwm_[i] / kPwmFull;
        speed_[i] += (target - speed_[i]) * blend;
    }
}

void DriveTrain::stall()
{
    speed_[0] = 0.0;
    speed_[1] = 0.0;
}

void DriveTrain::roll(double leftMm, double rightMm, std::vector<EncoderEdge> &edges)
{
    rollOne(Wheel::Left, leftMm, edges);
    rollOne(Wheel::Right, rightMm, edges);
}

void DriveTrain::rollOne(Wheel wheel, double mm, std::vector<EncoderEdge> &edges)
{
    // Channel A is high during the first half of every tick period and B
    // lags it by a quarter period. A rises at whole ticks going forward (B
    // low then) and at half ticks going backward (B high then).
    // The last step's `after`: the same quotient of the same sum.
    const double before = ticks_[index(wheel)];
    travelled_[index(wheel)] += mm;
    const double after = travelled_[index(wheel)] / mmPerTick_[index(wheel)];
    ticks_[index(wheel)] = after;
    if (after > before) {
        for (double edge = std::floor(before) + 1.0; edge <= after; edge += 1.0)
            edges.push_back(risingEdge(wheel, connector_[index(wheel)], true));
    } else if (after < before) {
        for (double edge = std::ceil(before - 0.5) - 0.5; edge >= after && edge < before; edge -= 1.0)
            edges.push_back(risingEdge(wheel, connector_[index(wheel)], false));
    }
}

} // namespace ronny::sim
