// Readings no robot can produce. The wire format has no checksum, so a lost
// byte can turn the next bytes into a well-formed frame that says 45056 mm.
// Such frames are suspect: counted and shown in the protocol inspector, but
// kept out of the map, the robot state and the sensor plot. The recording
// keeps every byte regardless.
//
// A frame is suspect when
// - an IR distance is neither a range code (below/above) nor within what the
//   sensor measures (ir_sensors.hpp),
// - a position is further from the previous one than the robot can drive in
//   the time between them (it reports every square it enters, so two
//   positions are neighbours unless the link was silent in between).
// Odometry is not checked: the comm unit sums it and relays it every 200 ms
// or once 100 mm are summed, a relay the UART refused comes saturated with
// the rest later, and a Bluetooth link may deliver several relays at once,
// so no value of one message is impossible.
#ifndef RONNY_MODEL_PLAUSIBILITY_CHECK_HPP
#define RONNY_MODEL_PLAUSIBILITY_CHECK_HPP

#include <QPoint>
#include <QString>
#include <optional>

#include "protocol/ronny_message.hpp"

namespace ronny::model {

class PlausibilityCheck {
public:
    // Generous bounds: a real robot stays inside them. 1.1 m/s is the wheel
    // speed at full PWM (firmware/core/control/control_motion.h), 400 mm a
    // square.
    static constexpr double kTopSpeedMmPerS = 1100.0;
    static constexpr double kMaxSquaresPerSecond = kTopSpeedMmPerS / 400.0 + 0.5;

    // Why `message`, received at session time `seconds`, cannot be physical;
    // empty when it can. Only plausible positions are remembered.
    QString suspectReason(const ronny::Message &message, double seconds);
    void reset();

private:
    QString checkDistances(const std::array<uint16_t, RONNY_IR_COUNT> &mm) const;
    QString checkPosition(QPoint cell, double seconds);

    std::optional<QPoint> lastPosition_;
    double lastPositionSeconds_ = 0;
};

} // namespace ronny::model

#endif
