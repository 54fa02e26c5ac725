// What the robot can do in a given time, to tell impossible input (a damaged
// stream, a replayed flood) from real motion. The bounds are generous: a real
// robot stays well inside them.
//
// Odometry: each message spends from a budget that refills at the robot's
// top speed and turn rate (its wheels at full speed, the same way or against
// each other) as session time passes, up to one second's worth: a Bluetooth
// link may hold messages back and hand over several at once, so no single
// message is impossible, but a stream that says the robot drove faster than
// its wheels turn is.
//
// Positions: the control unit reports every square it enters, so the next
// position is a neighbour of the last unless the link was silent between.
#ifndef RONNY_POSE_SPEED_LIMITS_HPP
#define RONNY_POSE_SPEED_LIMITS_HPP

#include <optional>

#include "pose/pose.hpp"

namespace ronny::pose {

class OdometryBudget {
public:
    // Full wheel speed (1.1 m/s) and both wheels against each other (about
    // 2,000 degrees a second), each with a quarter to spare.
    static const double kDistanceMmPerS;
    static const double kRotationDegPerS;
    static constexpr double kBurstS = 1.0;

    // Spends |distanceMm| and |rotationDeg| at session time `timeS`; false,
    // and nothing spent, when the budget does not hold them.
    bool spend(double distanceMm, double rotationDeg, double timeS);
    // Full again: a new session or a restarted robot.
    void reset() { lastS_.reset(); }

private:
    void refill(double timeS);

    std::optional<double> lastS_;
    double distanceMm_ = 0.0;
    double rotationDeg_ = 0.0;
};

// Squares per second the robot can cover, with half a square to spare.
extern const double kMaxSquaresPerS;

// Whether `to`, reported at `toS`, can follow `from`, reported at `fromS`
// (always when there was none); `squares` gets the distance in squares
// (the larger of the row and column differences).
bool positionReachable(const std::optional<MapSquare> &from, double fromS, MapSquare to, double toS, int &squares);

} // namespace ronny::pose

#endif
