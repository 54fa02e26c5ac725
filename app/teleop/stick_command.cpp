#include "teleop/stick_command.hpp"

#include <algorithm>
#include <cmath>

namespace ronny::teleop {

std::optional<session::DriveCommand> stickCommand(double x, double y)
{
    if (!std::isfinite(x) || !std::isfinite(y)) {
        return std::nullopt;
    }
    x = std::clamp(x, -1.0, 1.0);
    y = std::clamp(y, -1.0, 1.0);
    if (std::hypot(x, y) < kStickDeadZone) {
        return std::nullopt;
    }
    // 0 degrees straight forward, 90 to the right, -90 to the left.
    const double degrees = std::atan2(x, y) * 180.0 / M_PI;
    using session::DriveCommand;
    if (std::abs(degrees) <= 22.5) {
        return DriveCommand::Forward;
    }
    if (std::abs(degrees) >= 112.5) {
        return DriveCommand::Backward;
    }
    if (degrees > 0) {
        return degrees < 67.5 ? DriveCommand::ForwardRight : DriveCommand::RotateRight;
    }
    return degrees > -67.5 ? DriveCommand::ForwardLeft : DriveCommand::RotateLeft;
}

} // namespace ronny::teleop
