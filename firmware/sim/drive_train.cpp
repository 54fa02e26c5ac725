#include "sim/drive_train.hpp"

#include <algorithm>
#include <cmath>

#include "sim/robot_geometry.hpp"

namespace ronny::sim {

EncoderEdge risingEdge(Wheel wheel, bool forward)
{
    const sensor_encoder connector =
        sensor_wheel_encoder(wheel == Wheel::Left ? SENSOR_WHEEL_LEFT : SENSOR_WHEEL_RIGHT);
    const bool mirrored = connector == SENSOR_ENCODER_R;
    return {wheel, connector, forward, true, forward == mirrored};
}

DriveTrain::DriveTrain(double mismatch)
    : gain_{1.0 + mismatch / 2.0, 1.0 - mismatch / 2.0}, motorLag_(kMotorTimeConstantS)
{
}

void DriveTrain::setPwm(Wheel wheel, int pwm) { pwm_[index(wheel)] = std::clamp(pwm, -kPwmFull, kPwmFull); }

void DriveTrain::accelerate(double dtS)
{
    const double blend = motorLag_.forStep(dtS);
    for (int i = 0; i < 2; ++i) {
        const double target = kTopSpeedMmPerS * gain_[i] * pwm_[i] / kPwmFull;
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
    const double after = travelled_[index(wheel)] / kMmPerTick;
    ticks_[index(wheel)] = after;
    if (after > before) {
        for (double edge = std::floor(before) + 1.0; edge <= after; edge += 1.0)
            edges.push_back(risingEdge(wheel, true));
    } else if (after < before) {
        for (double edge = std::ceil(before - 0.5) - 0.5; edge >= after && edge < before; edge -= 1.0)
            edges.push_back(risingEdge(wheel, false));
    }
}

} // namespace ronny::sim
