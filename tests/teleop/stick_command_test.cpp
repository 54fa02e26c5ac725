// The left stick's directions as the six drive commands, its dead zone,
// and values no stick should send.
#include <cmath>
#include <gtest/gtest.h>
#include <limits>

#include "teleop/stick_command.hpp"

using ronny::session::DriveCommand;
using ronny::teleop::kStickDeadZone;
using ronny::teleop::stickCommand;

namespace {
// The stick pushed all the way out at `degrees` (0 forward, 90 right).
std::optional<DriveCommand> pushedAt(double degrees, double out = 1.0)
{
    const double radians = degrees * M_PI / 180.0;
    return stickCommand(out * std::sin(radians), out * std::cos(radians));
}
} // namespace

TEST(StickCommand, EachDirectionIsItsCommand)
{
    EXPECT_EQ(pushedAt(0), DriveCommand::Forward);
    EXPECT_EQ(pushedAt(45), DriveCommand::ForwardRight);
    EXPECT_EQ(pushedAt(-45), DriveCommand::ForwardLeft);
    EXPECT_EQ(pushedAt(90), DriveCommand::RotateRight);
    EXPECT_EQ(pushedAt(-90), DriveCommand::RotateLeft);
    EXPECT_EQ(pushedAt(180), DriveCommand::Backward);
    // Backward takes the back diagonals: the robot has no backward turns.
    EXPECT_EQ(pushedAt(135), DriveCommand::Backward);
    EXPECT_EQ(pushedAt(-135), DriveCommand::Backward);
}

TEST(StickCommand, SectorEdgesAreFortyFiveDegreesWide)
{
    EXPECT_EQ(pushedAt(20), DriveCommand::Forward);
    EXPECT_EQ(pushedAt(25), DriveCommand::ForwardRight);
    EXPECT_EQ(pushedAt(65), DriveCommand::ForwardRight);
    EXPECT_EQ(pushedAt(70), DriveCommand::RotateRight);
    EXPECT_EQ(pushedAt(110), DriveCommand::RotateRight);
    EXPECT_EQ(pushedAt(115), DriveCommand::Backward);
    EXPECT_EQ(pushedAt(-25), DriveCommand::ForwardLeft);
    EXPECT_EQ(pushedAt(-70), DriveCommand::RotateLeft);
}

TEST(StickCommand, NothingInsideTheDeadZone)
{
    for (double degrees = -180; degrees < 180; degrees += 15) {
        EXPECT_FALSE(pushedAt(degrees, kStickDeadZone * 0.95)) << degrees;
        EXPECT_TRUE(pushedAt(degrees, kStickDeadZone * 1.05)) << degrees;
    }
    EXPECT_FALSE(stickCommand(0, 0));
}

TEST(StickCommand, ValuesOutOfRangeAreTheEdgeAndNotANumberIsTheCentre)
{
    EXPECT_EQ(stickCommand(0, 7.5), DriveCommand::Forward);
    EXPECT_EQ(stickCommand(-1e9, 0), DriveCommand::RotateLeft);
    EXPECT_EQ(stickCommand(1e300, 1e300), DriveCommand::ForwardRight);
    const double nan = std::numeric_limits<double>::quiet_NaN();
    const double inf = std::numeric_limits<double>::infinity();
    EXPECT_FALSE(stickCommand(nan, 1));
    EXPECT_FALSE(stickCommand(1, nan));
    EXPECT_FALSE(stickCommand(inf, 0));
}
