// The robot marker as a user steering the simulated robot from the map sees
// it (issue 24's findings, each reproduced): a new session starts a new
// robot, the marker greys when the link closes, it stays with the robot when
// its switch goes to manual in the middle of a mission or the robot is
// reset, and a kept map never joins the old path to the new one.
#include <QComboBox>
#include <QPushButton>
#include <cmath>
#include <gtest/gtest.h>

#include "tests/support/event_loop.hpp"
#include "link/sim_link.hpp"
#include "pose/map_area.hpp"
#include "sim/robot_frame.hpp"
#include "station/main_window.hpp"
#include "tests/support/temporary_settings.hpp"
#include "widgets/map_panel.hpp"
#include "widgets/sim_controls.hpp"

using namespace ronny::link;
using namespace ronny::session;
using namespace ronny::model;
using namespace ronny::station;
using namespace ronny::test;

namespace {

class RobotMarker : public ::testing::Test {
protected:
    void SetUp() override
    {
        window.show();
        open();
    }
    void open()
    {
        ASSERT_TRUE(window.session().openSimulation(QStringLiteral(RONNY_TEST_MAZE_DIR "/01-straight.txt")));
        ASSERT_TRUE(waitUntil([&] { return window.session().link()->state() == LinkState::Open; }));
        // The robot reports its mode at power-on: the estimate starts in the
        // start area.
        ASSERT_TRUE(waitUntil([&] { return map().pose().has_value(); }, 5000));
    }
    void toManual()
    {
        window.simControls()->modeSwitch()->setCurrentIndex(1);
        ASSERT_TRUE(waitUntil([&] { return window.session().models().robot().mode() == RobotMode::Manual; }, 5000));
    }
    void hold(DriveCommand command, int ms)
    {
        window.teleop().press(command);
        spin(ms);
        window.teleop().releaseAll();
        spin(400); // stopped, the last odometry in
    }
    const MapModel &map() { return window.session().models().map(); }
    SimLink *sim() { return qobject_cast<SimLink *>(window.session().link()); }
    ronny::sim::MapPose truth() { return ronny::sim::RobotFrame(sim()->maze()).toMapPose(sim()->truePose()); }
    double mmOff() { return std::hypot(map().pose()->xMm - truth().xMm, map().pose()->yMm - truth().yMm); }
    double degreesOff()
    {
        return std::abs(ronny::pose::degreesBetween(map().pose()->headingDeg.value_or(1000), truth().headingDeg));
    }
    ronny::widgets::MapView *view() { return window.mapPanel()->view(); }

    TemporarySettings settings;
    MainWindow window{settings.settings()};
};

} // namespace

TEST_F(RobotMarker, CloseAndOpenStartsTheNewRobotFacingNorthInTheStartArea)
{
    toManual();
    hold(DriveCommand::RotateLeft, 250);
    ASSERT_GT(std::abs(ronny::pose::degreesBetween(0.0, *map().pose()->headingDeg)), 45.0);
    window.session().close();
    open();
    // Before: the old robot's heading stayed, and the new robot, driving
    // north, moved the marker west.
    EXPECT_NEAR(*map().pose()->headingDeg, 0.0, 1e-9);
    EXPECT_EQ(map().pose()->square(), ronny::pose::kStartArea);
    toManual();
    hold(DriveCommand::Forward, 500);
    EXPECT_LT(mmOff(), 100.0);
    EXPECT_LT(map().pose()->xMm, 17 * 400.0 - 100) << "north decreases x";
    EXPECT_NEAR(map().pose()->yMm, 16 * 400.0, 60.0);
}

TEST_F(RobotMarker, ATurnInPlaceTurnsTheMarkerAsTheRobot)
{
    toManual();
    hold(DriveCommand::RotateLeft, 500);
    // The panel and the marker show the same heading, the robot's.
    EXPECT_LT(degreesOff(), 10.0);
    EXPECT_TRUE(window.sensorPanel()->headingText().startsWith(
        QString::number(std::lround(*map().pose()->headingDeg) % 360) + QStringLiteral("°")));
    EXPECT_TRUE(view()->markerToolTip().contains(window.sensorPanel()->headingText()))
        << view()->markerToolTip().toStdString();
}

TEST_F(RobotMarker, ClosingTheLinkGreysTheMarkerAndSaysWhy)
{
    EXPECT_FALSE(view()->showsStaleRobot());
    window.session().close();
    // Before, a closed link left it bright blue (a lost one greyed it).
    EXPECT_TRUE(view()->showsStaleRobot());
    EXPECT_TRUE(view()->markerToolTip().contains(QStringLiteral("closed"))) << view()->markerToolTip().toStdString();
    EXPECT_FALSE(view()->markerRect().isEmpty()) << "the marker stays where the robot was";
}

TEST_F(RobotMarker, KeepingTheMapNeverJoinsTheOldPathToTheNew)
{
    ASSERT_TRUE(window.mapPanel()->keepMapBox()->isChecked());
    toManual();
    hold(DriveCommand::Forward, 1200);
    const std::size_t runs = map().path().runCount();
    const auto oldEnd = map().path().points().back();
    window.session().close();
    open();
    toManual();
    hold(DriveCommand::Forward, 400);
    ASSERT_GT(map().path().runCount(), runs);
    // The new run starts in the start area, not at the old robot's last point.
    const auto newStart = map().path().points()[map().path().runBegin(map().path().runCount() - 1)];
    EXPECT_GT(std::hypot(newStart.xMm - oldEnd.xMm, newStart.yMm - oldEnd.yMm), 300.0);
    EXPECT_EQ(ronny::pose::squareAt(newStart.xMm, newStart.yMm), ronny::pose::kStartArea);
}

TEST_F(RobotMarker, TheSwitchToManualMidMissionLeavesTheMarkerWithTheRobot)
{
    window.startSimulatedMission();
    // Into the maze: two squares north of the start area.
    ASSERT_TRUE(waitUntil([&] { return truth().xMm < 16 * 400.0 - 200; }, 15000));
    toManual();
    spin(500);
    EXPECT_LT(mmOff(), 150.0);
    hold(DriveCommand::Backward, 500);
    // Before, the marker went four squares outside the maze.
    EXPECT_LT(mmOff(), 150.0);
    EXPECT_LT(degreesOff(), 10.0);
    EXPECT_TRUE(ronny::pose::inMazeArea(map().pose()->square()));
    EXPECT_FALSE(view()->markerRect().isEmpty());
}

TEST_F(RobotMarker, ResettingTheRobotPutsTheMarkerBackInTheStartArea)
{
    toManual();
    hold(DriveCommand::Forward, 800);
    ASSERT_NE(map().pose()->square(), ronny::pose::kStartArea);
    const std::size_t runs = map().path().runCount();
    window.simControls()->resetButton()->click();
    ASSERT_TRUE(waitUntil([&] { return map().pose() && map().pose()->square() == ronny::pose::kStartArea; }, 5000));
    EXPECT_NEAR(*map().pose()->headingDeg, 0.0, 1e-9);
    EXPECT_LT(mmOff(), 60.0);
    toManual();
    hold(DriveCommand::Forward, 300);
    EXPECT_GT(map().path().runCount(), runs);
}
