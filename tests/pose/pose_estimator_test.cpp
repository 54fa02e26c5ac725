// The estimator's rules, message by message (pose_estimator.hpp).
#include <gtest/gtest.h>

#include <cmath>

#include "pose/map_area.hpp"
#include "pose/pose_estimator.hpp"
#include "protocol/ronny_message.hpp"

namespace ronny::pose {
namespace {

constexpr double kPi = 3.14159265358979323846;

ronny::Message position(int x, int y)
{
    Msg<RONNY_MSG_POSITION> message;
    message.x = x;
    message.y = y;
    return message;
}

ronny::Message odometry(int distanceMm, int rotationDeg)
{
    Msg<RONNY_MSG_ODOMETRY> message;
    message.distance_mm = distanceMm;
    message.rotation_deg = rotationDeg;
    return message;
}

ronny::Message odometry2015(int distanceMm)
{
    Msg<RONNY_MSG_ODOMETRY_2015> message;
    message.distance_mm = distanceMm;
    return message;
}

ronny::Message autonomous() { return Msg<RONNY_MSG_AUTONOMOUS_MODE>{}; }
ronny::Message manual() { return Msg<RONNY_MSG_MANUAL_MODE>{}; }

constexpr double kStartAreaX = 17 * 400.0;
constexpr double kStartAreaY = 16 * 400.0;

TEST(PoseEstimator, OdometryStartsInTheStartAreaFacingNorth)
{
    PoseEstimator estimator;
    EXPECT_FALSE(estimator.pose().has_value());
    EXPECT_TRUE(estimator.apply(odometry(100, 0), 0.1).poseChanged);
    ASSERT_TRUE(estimator.pose().has_value());
    EXPECT_DOUBLE_EQ(estimator.pose()->xMm, kStartAreaX - 100); // north decreases x
    EXPECT_DOUBLE_EQ(estimator.pose()->yMm, kStartAreaY);
    EXPECT_DOUBLE_EQ(*estimator.pose()->headingDeg, 0.0);
    EXPECT_EQ(estimator.pose()->positionSource, PoseSource::Odometry);
    EXPECT_EQ(estimator.pose()->square(), kStartArea);
}

TEST(PoseEstimator, AnArcIsFollowedExactly)
{
    // A quarter circle to the left in 90 messages of 1 mm and 1 degree: a
    // radius of 90 / (pi / 2) mm, ending a radius ahead and a radius to the
    // west, facing west.
    PoseEstimator estimator;
    for (int i = 0; i < 90; ++i)
        estimator.apply(odometry(1, 1), 0.01 * i);
    const double radius = 90 / (kPi / 2);
    EXPECT_NEAR(estimator.pose()->xMm, kStartAreaX - radius, 1e-6);
    EXPECT_NEAR(estimator.pose()->yMm, kStartAreaY - radius, 1e-6);
    EXPECT_NEAR(*estimator.pose()->headingDeg, 90.0, 1e-9);
}

TEST(PoseEstimator, TurningInPlaceTurnsAndAddsTheTurnStillInTheSensorUnit)
{
    PoseEstimator estimator;
    estimator.apply(autonomous(), 0.0);
    estimator.apply(position(16, 16), 0.0);
    for (int i = 0; i < 10; ++i)
        EXPECT_TRUE(estimator.apply(odometry(0, 6), 0.01 * i).poseChanged);
    // Sixty degrees reported, and a third of a message's turn (2 of the last
    // 6) most likely made but not yet sent.
    EXPECT_NEAR(*estimator.pose()->headingDeg, 62.0, 1e-9);
    EXPECT_DOUBLE_EQ(estimator.pose()->xMm, 16 * 400.0);
    EXPECT_DOUBLE_EQ(estimator.pose()->yMm, 16 * 400.0);
    EXPECT_EQ(estimator.pose()->positionSource, PoseSource::Position); // it did not move
    EXPECT_EQ(estimator.pose()->headingSource, PoseSource::Odometry);
    // The next message carries what waited: the guess is gone.
    estimator.apply(odometry(10, 0), 0.2);
    EXPECT_NEAR(*estimator.pose()->headingDeg, 60.0, 1e-9);
    // Right turns go the other way round, past north.
    for (int i = 0; i < 20; ++i)
        estimator.apply(odometry(0, -6), 0.3 + 0.01 * i);
    EXPECT_NEAR(*estimator.pose()->headingDeg, 360.0 - 60.0 - 2.0, 1e-9);
}

TEST(PoseEstimator, APositionPlacesTheRobotInItsSquareOnTheMiddleLine)
{
    PoseEstimator estimator;
    estimator.apply(autonomous(), 0.0);
    estimator.apply(odometry(110, 3), 0.5); // a little off the middle line
    estimator.apply(odometry(200, -3), 1.0);
    ASSERT_TRUE(estimator.apply(position(16, 16), 1.1).poseChanged);
    // Along the way it came (north) the odometry says where it is; across
    // it, the middle line.
    EXPECT_NEAR(estimator.pose()->xMm, kStartAreaX - 310, 0.5);
    EXPECT_DOUBLE_EQ(estimator.pose()->yMm, 16 * 400.0);
    EXPECT_EQ(estimator.pose()->positionSource, PoseSource::Position);
    // A report of the next square while the odometry lags behind it: the
    // robot is at least at its edge (where it takes a corner on an arc).
    estimator.apply(odometry(100, 0), 1.5);
    estimator.apply(position(15, 16), 1.6);
    EXPECT_DOUBLE_EQ(estimator.pose()->xMm, 15 * 400.0 + 199);
    EXPECT_EQ(estimator.pose()->square(), (MapSquare{15, 16}));
    // Its heading is the odometry's, which agrees with the move: north.
    EXPECT_DOUBLE_EQ(*estimator.pose()->headingDeg, 0.0);
    EXPECT_EQ(estimator.pose()->headingSource, PoseSource::Odometry);
}

TEST(PoseEstimator, AMoveDrawsAnOdometryHeadingCloseToItTowardsIt)
{
    PoseEstimator estimator;
    estimator.apply(autonomous(), 0.0);
    estimator.apply(position(16, 16), 0.0);
    estimator.apply(odometry(0, 1), 0.1);
    estimator.apply(odometry(0, 1), 0.15);
    estimator.apply(odometry(0, 6), 0.2);
    estimator.apply(odometry(300, 0), 0.6);
    // Eight degrees off a move north: a quarter of the way back.
    estimator.apply(position(15, 16), 0.7);
    EXPECT_DOUBLE_EQ(*estimator.pose()->headingDeg, 6.0);
    EXPECT_EQ(estimator.pose()->headingSource, PoseSource::Odometry);
    estimator.apply(odometry(0, 44), 0.8);
    estimator.apply(odometry(20, 0), 0.9);
    estimator.apply(position(14, 16), 1.6); // 50 degrees off: it is turning, the odometry's stays
    EXPECT_DOUBLE_EQ(*estimator.pose()->headingDeg, 50.0);
}

TEST(PoseEstimator, TheStartSquareComesFacingNorthAnyOtherFirstPositionWithNoHeading)
{
    PoseEstimator entering;
    entering.apply(position(16, 16), 0.0);
    EXPECT_DOUBLE_EQ(*entering.pose()->headingDeg, 0.0);
    EXPECT_EQ(entering.pose()->headingSource, PoseSource::Position);
}

TEST(PoseEstimator, AFirstPositionHasNoHeadingUntilTheRobotMoves)
{
    // A station that connects in the middle of a mission.
    PoseEstimator estimator;
    estimator.apply(position(12, 16), 0.0);
    EXPECT_FALSE(estimator.pose()->headingDeg.has_value());
    estimator.apply(odometry(0, 90), 0.1); // turned, from what?
    EXPECT_FALSE(estimator.pose()->headingDeg.has_value());
    estimator.apply(position(12, 15), 1.0); // west
    EXPECT_DOUBLE_EQ(*estimator.pose()->headingDeg, 90.0);
    EXPECT_EQ(estimator.pose()->headingSource, PoseSource::Position);
}

TEST(PoseEstimator, ReportedModesRestartInTheStartAreaOrLeaveTheRobotWhereItIs)
{
    PoseEstimator estimator;
    estimator.apply(position(12, 16), 0.0);
    const auto first = estimator.segment();
    // The first report of a session: the robot is starting.
    EXPECT_TRUE(estimator.apply(autonomous(), 1.0).poseChanged);
    EXPECT_EQ(estimator.pose()->square(), kStartArea);
    EXPECT_EQ(estimator.pose()->positionSource, PoseSource::StartArea);
    EXPECT_NE(estimator.segment(), first);
    // The robot drives in, then its switch is set to manual: it stays.
    estimator.apply(position(16, 16), 2.0);
    estimator.apply(position(15, 16), 2.5);
    const auto beforeSwitch = estimator.segment();
    EXPECT_FALSE(estimator.apply(manual(), 3.0).poseChanged);
    EXPECT_EQ(estimator.pose()->square(), (MapSquare{15, 16}));
    EXPECT_NE(estimator.segment(), beforeSwitch); // the path does not join across it
    // The same mode again: the control unit restarted (power-on, reset).
    estimator.apply(manual(), 4.0);
    EXPECT_EQ(estimator.pose()->square(), kStartArea);
    EXPECT_DOUBLE_EQ(*estimator.pose()->headingDeg, 0.0);
    EXPECT_EQ(estimator.counters().restarts, 2u);
    // A change of mode with the regulator report right after it: the control
    // unit powered up (reset) with its switch the other way.
    estimator.apply(odometry(300, 0), 5.0);
    ASSERT_NE(estimator.pose()->square(), kStartArea);
    estimator.apply(autonomous(), 6.0);
    EXPECT_NE(estimator.pose()->square(), kStartArea);
    Msg<RONNY_MSG_REGULATOR_SETTINGS> regulator;
    EXPECT_TRUE(estimator.apply(regulator, 6.01).poseChanged);
    EXPECT_EQ(estimator.pose()->square(), kStartArea);
    // The same report in answer to the station's request moves nothing.
    estimator.apply(odometry(300, 0), 7.0);
    EXPECT_FALSE(estimator.apply(regulator, 8.0).poseChanged);
    EXPECT_NE(estimator.pose()->square(), kStartArea);
}

TEST(PoseEstimator, ANewSessionForgetsEverything)
{
    PoseEstimator estimator;
    estimator.apply(odometry(0, 77), 0.0);
    const auto segment = estimator.segment();
    estimator.startSession();
    EXPECT_FALSE(estimator.pose().has_value());
    EXPECT_NE(estimator.segment(), segment);
    // The next robot's first drive starts north from the start area, not
    // on the old robot's heading.
    estimator.apply(odometry(50, 0), 0.1);
    EXPECT_DOUBLE_EQ(*estimator.pose()->headingDeg, 0.0);
    EXPECT_DOUBLE_EQ(estimator.pose()->xMm, kStartAreaX - 50);
}

TEST(PoseEstimator, The2015OdometryCarriesTheMovesHeadingInAutonomousModeOnly)
{
    PoseEstimator estimator;
    estimator.apply(autonomous(), 0.0);
    estimator.apply(position(16, 16), 1.0);
    estimator.apply(position(16, 17), 2.0); // east
    EXPECT_DOUBLE_EQ(*estimator.pose()->headingDeg, 270.0);
    EXPECT_EQ(estimator.pose()->headingSource, PoseSource::Position);
    estimator.apply(odometry2015(100), 2.5);
    EXPECT_DOUBLE_EQ(estimator.pose()->yMm, 17 * 400.0 + 100);
    EXPECT_EQ(estimator.pose()->positionSource, PoseSource::Odometry);
    // In manual mode the robot may have turned at any time.
    estimator.apply(manual(), 3.0);
    estimator.apply(odometry2015(100), 3.5);
    ASSERT_TRUE(estimator.pose().has_value());
    EXPECT_FALSE(estimator.pose()->headingDeg.has_value());
    EXPECT_EQ(estimator.pose()->headingSource, PoseSource::Unknown);
    EXPECT_EQ(estimator.pose()->positionSource, PoseSource::Unknown);
    EXPECT_DOUBLE_EQ(estimator.pose()->yMm, 17 * 400.0 + 100); // where it was last known
}

TEST(PoseEstimator, PositionsOutsideTheMapOrAnyMazeAreRefused)
{
    PoseEstimator estimator;
    estimator.apply(position(16, 16), 0.0);
    for (const auto &[x, y] : {std::pair{40, 5}, {255, 255}, {16, 1}, {1, 16}, {18, 16}, {16, 31}}) {
        const auto verdict = estimator.apply(position(x, y), 10.0);
        EXPECT_FALSE(verdict.suspect.empty()) << x << ", " << y;
        EXPECT_FALSE(verdict.poseChanged);
        EXPECT_EQ(estimator.pose()->square(), (MapSquare{16, 16}));
    }
    EXPECT_EQ(estimator.counters().suspectPositions, 6u);
    EXPECT_NE(estimator.apply(position(40, 5), 11.0).suspect.find("outside the 33 x 33 map"), std::string::npos);
    EXPECT_NE(estimator.apply(position(16, 1), 11.0).suspect.find("outside any maze"), std::string::npos);
    // The corners of where a maze can be are fine.
    estimator.setSpeedChecked(false);
    for (const auto &[x, y] : {std::pair{2, 2}, {2, 30}, {17, 16}, {17, 2}})
        EXPECT_TRUE(estimator.apply(position(x, y), 20.0).suspect.empty()) << x << ", " << y;
}

TEST(PoseEstimator, PositionJumpsBeyondTheRobotsSpeedAreRefusedUnlessTimeAllowsThem)
{
    PoseEstimator estimator;
    estimator.apply(position(16, 16), 0.0);
    EXPECT_FALSE(estimator.apply(position(6, 16), 1.0).suspect.empty()); // 10 squares in 1 s
    EXPECT_TRUE(estimator.apply(position(15, 16), 1.1).suspect.empty()); // a neighbour
    EXPECT_TRUE(estimator.apply(position(6, 16), 10.0).suspect.empty()); // the link was silent
    // Not checked where speeds mean nothing (a simulator faster than real time).
    estimator.setSpeedChecked(false);
    EXPECT_TRUE(estimator.apply(position(16, 16), 10.1).suspect.empty());
}

TEST(PoseEstimator, OdometryFasterThanTheWheelsIsRefused)
{
    PoseEstimator estimator;
    estimator.apply(position(10, 16), 0.0);
    // At the robot's pace (1 m/s) everything counts.
    for (int i = 0; i < 20; ++i)
        EXPECT_TRUE(estimator.apply(odometry(100, 0), 0.1 * (i + 1)).suspect.empty());
    // A flood: 2,000 of the same within a tenth of a second.
    int refused = 0;
    for (int i = 0; i < 2000; ++i)
        refused += estimator.apply(odometry(0, 100), 2.1 + i * 5e-5).suspect.empty() ? 0 : 1;
    EXPECT_GT(refused, 1900);
    EXPECT_EQ(estimator.counters().suspectOdometry, static_cast<uint64_t>(refused));
}

TEST(PoseEstimator, OdometryWithNoPositionEverStaysInTheMaze)
{
    // A robot that sends nothing but odometry north, on and on (at a pace
    // its wheels could drive): the estimate stops at the edge of where any
    // maze can be, and the rest is refused.
    PoseEstimator estimator;
    int refused = 0;
    for (int i = 0; i < 2000; ++i) {
        refused += estimator.apply(odometry(100, 0), 0.1 * i).suspect.empty() ? 0 : 1;
        ASSERT_TRUE(inMazeArea(estimator.pose()->square())) << i;
    }
    EXPECT_EQ(estimator.pose()->square().x, kStartSquare.x - kMazeReach);
    EXPECT_GT(refused, 1900);
    EXPECT_EQ(estimator.counters().suspectOdometry, static_cast<uint64_t>(refused));
}

} // namespace
} // namespace ronny::pose
