// A gamepad's left stick as one of the six drive commands: the direction
// it points, in eight sectors of 45 degrees (backward takes the three at
// the back, as the robot has no backward turns), and nothing inside the
// dead zone, where a stick at rest wanders.
#ifndef RONNY_TELEOP_STICK_COMMAND_HPP
#define RONNY_TELEOP_STICK_COMMAND_HPP

#include <optional>

#include "session/command_frames.hpp"

namespace ronny::teleop {

// A third of the way out: worn sticks rest up to about a fifth out.
constexpr double kStickDeadZone = 0.35;

// x to the right, y forward, each -1 to 1 (values beyond are taken as the
// edge; a value that is not a number as the centre).
std::optional<session::DriveCommand> stickCommand(double x, double y);

} // namespace ronny::teleop

#endif
