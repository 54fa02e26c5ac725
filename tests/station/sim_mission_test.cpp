// End to end: the station connected to the in-process simulated robot runs a
// full autonomous mission; afterwards its map model shows the goal, the walls
// seen, and the robot back where it started.
#include <QElapsedTimer>
#include <cmath>
#include <gtest/gtest.h>
#include <QtMath>

#include "link/sim_link.hpp"
#include "pose/map_area.hpp"
#include "sim/robot_frame.hpp"
#include "station/main_window.hpp"
#include "tests/support/event_loop.hpp"
#include "tests/support/temporary_settings.hpp"

using namespace ronny::link;
using namespace ronny::session;
using namespace ronny::model;
using namespace ronny::station;
using namespace ronny::test;
using ronny::model::TuningValue;

namespace {
QString maze(const char *name) { return QStringLiteral(RONNY_TEST_MAZE_DIR "/") + QLatin1String(name); }

// The window with the simulated robot open in a maze, at real-time pace.
class SimulatedRobotWindow : public ::testing::Test {
protected:
    void SetUp() override
    {
        window.show();
        ASSERT_TRUE(window.session().openSimulation(maze("01-straight.txt")));
        ASSERT_TRUE(waitUntil([&] { return window.session().link()->state() == LinkState::Open; }));
    }
    const RobotState &robot() { return window.session().models().robot(); }
    SimLink *sim() { return qobject_cast<SimLink *>(window.session().link()); }

    TemporarySettings settings;
    MainWindow window{settings.settings()};
};
} // namespace

TEST(SimMission, UnreadableMazeIsRefusedWithTheProblem)
{
    QString error;
    EXPECT_EQ(SimLink::create(maze("no-such-maze.txt"), &error), nullptr);
    EXPECT_FALSE(error.isEmpty());
}

TEST(SimMission, TheBuiltInRobotIsTheSessionsRobotProfile)
{
    TemporarySettings settings;
    MainWindow window(settings.settings());
    ronny::sim::RobotProfile robot;
    robot.name = "test-robot";
    robot.irSpread[RONNY_IR_LEFT_FRONT] = {60.0, 1.0}; // reads 60 mm far
    window.session().setSimulationRobot(robot);
    ASSERT_TRUE(window.session().openSimulation(maze("01-straight.txt")));
    const RobotState &state = window.session().models().robot();
    ASSERT_TRUE(waitUntil([&] { return state.distances().has_value(); }));
    // Centred in the start area: 140 mm to each side wall.
    EXPECT_NEAR((*state.distances())[RONNY_IR_LEFT_FRONT], 200, 12);
    EXPECT_NEAR((*state.distances())[RONNY_IR_LEFT_REAR], 140, 12);
    const LinkDescription described = window.session().link()->description();
    EXPECT_TRUE(described.settings.contains({QStringLiteral("robot"), QStringLiteral("test-robot")}));
}

TEST(SimMission, FullAutonomousMissionEndsWithTheMapComplete)
{
    TemporarySettings settings;
    MainWindow window(settings.settings());
    window.show();
    ASSERT_TRUE(window.session().openSimulation(maze("06-loop.txt")))
        << window.connectionBar()->statusText().toStdString();
    auto *sim = qobject_cast<SimLink *>(window.session().link());
    ASSERT_NE(sim, nullptr);
    // Faster than real time, so the test takes seconds, not minutes; pacing
    // is the only difference from a live session.
    sim->setSpeed(40);
    window.startSimulatedMission();

    QElapsedTimer clock;
    clock.start();
    ASSERT_TRUE(waitUntil([&] { return sim->missionStopped(); }, 170000))
        << "mission state " << sim->missionState().toStdString() << " after " << clock.elapsed() << " ms";
    spin(200); // the last bytes on their way

    const MapModel &map = window.session().models().map();
    EXPECT_EQ(window.session().models().robot().mode(), RobotMode::Autonomous);
    ASSERT_TRUE(map.goal().has_value());
    EXPECT_GT(map.count(CellState::Wall), 8);
    ASSERT_TRUE(map.robot().has_value());
    ASSERT_GT(map.path().runCount(), 0u);
    // The mission begins in the start area south of the start square
    // (16,16) and ends back there, the marker drawn (before, it went missing
    // below the window's edge) and where the robot is.
    const QPoint startArea(MapWindow::kStartCoordinate + 1, MapWindow::kStartCoordinate);
    const auto &first = map.path().points()[map.path().runBegin(map.path().runCount() - 1)];
    EXPECT_EQ(ronny::pose::squareAt(first.xMm, first.yMm), (ronny::pose::MapSquare{startArea.x(), startArea.y()}));
    EXPECT_EQ(*map.robot(), startArea) << "robot at " << map.robot()->x() << "," << map.robot()->y();
    const QRect marker = window.mapPanel()->view()->markerRect();
    EXPECT_FALSE(marker.isEmpty());
    EXPECT_TRUE(window.mapPanel()->view()->rect().contains(marker.center()));
    const ronny::sim::MapPose truth = ronny::sim::RobotFrame(sim->maze()).toMapPose(sim->truePose());
    EXPECT_LT(std::hypot(map.pose()->xMm - truth.xMm, map.pose()->yMm - truth.yMm), 200.0);
    // 06-loop.txt has 15 drivable maze squares, all of which the mission maps.
    EXPECT_EQ(map.count(CellState::Drivable), 15);
    EXPECT_GT(window.session().models().robot().totalDistanceMm(), 4000);
    EXPECT_EQ(window.session().models().stats().totals().errors[RONNY_ERROR_UNKNOWN_HEADER], 0);
    EXPECT_EQ(window.session().models().stats().totals().errors[RONNY_ERROR_INVALID_PAYLOAD], 0);
    // Everything received stays visible in the sliding window.
    const QRect bounds = map.window().dataBounds();
    EXPECT_TRUE(map.window().contains(bounds.topLeft()));
    EXPECT_TRUE(map.window().contains(bounds.bottomRight()));
    std::printf("mission over after %.1f s wall time: %d drivable, %d walls, goal (%d,%d), robot (%d,%d)\n",
                clock.elapsed() / 1000.0, map.count(CellState::Drivable), map.count(CellState::Wall),
                map.goal()->x(), map.goal()->y(), map.robot()->x(), map.robot()->y());
}

TEST(SimMission, ManualSessionDrivesTheSimulatedRobot)
{
    TemporarySettings settings;
    MainWindow window(settings.settings());
    window.show();
    ASSERT_TRUE(window.session().openSimulation(maze("01-straight.txt")));
    ASSERT_TRUE(waitUntil([&] { return window.session().link()->state() == LinkState::Open; }));
    EXPECT_TRUE(window.simControls()->startButton()->isEnabled());

    // The robot's switch to manual: the control unit reports manual mode and
    // teleop opens up.
    window.simControls()->modeSwitch()->setCurrentIndex(1);
    ASSERT_TRUE(waitUntil([&] { return window.session().models().robot().mode() == RobotMode::Manual; }, 5000));
    ASSERT_FALSE(window.teleop().isBlocked()) << window.teleop().blockedReason().toStdString();

    window.teleop().press(DriveCommand::Forward);
    const bool moved = waitUntil([&] { return window.session().models().robot().totalDistanceMm() > 50; }, 5000);
    window.teleop().releaseAll();
    EXPECT_TRUE(moved) << "distance " << window.session().models().robot().totalDistanceMm();
    EXPECT_GT(window.session().models().stats().totals().bytesOut, 0);
}

TEST_F(SimulatedRobotWindow, TuningPanelShowsWhatTheSimulatedFirmwareReports)
{
    ronny::widgets::TuningPanel *panel = window.tuningPanel();
    // The station asks on opening; the control unit answers with its defaults.
    ASSERT_TRUE(waitUntil([&] { return panel->robotText(TuningValue::Kp) != QStringLiteral("robot: unknown"); }, 5000));
    EXPECT_EQ(panel->robotText(TuningValue::Kp), QStringLiteral("robot: 3200"));
    EXPECT_EQ(panel->robotText(TuningValue::Kd), QStringLiteral("robot: 4640"));
    // The robot says its settings at power-on and to the station's request:
    // the log says them once.
    spin(1000);
    EXPECT_EQ(panel->logText().count(QStringLiteral("robot reports KP 3200")), 1) << panel->logText().toStdString();

    panel->kpField()->edit()->setText(QStringLiteral("3264"));
    panel->kpField()->sendButton()->click();
    ASSERT_TRUE(waitUntil([&] { return panel->robotText(TuningValue::Kp) == QStringLiteral("robot: 3264"); }, 5000))
        << panel->robotText(TuningValue::Kp).toStdString();
    EXPECT_TRUE(panel->logText().contains(QStringLiteral("robot reports KP 3264, KD 4640")))
        << panel->logText().toStdString();
    // The communication unit reports its bus counters once a second.
    ASSERT_TRUE(waitUntil([&] { return window.sensorPanel()->busHealthText() != QStringLiteral("not reported"); }, 3000));
    EXPECT_TRUE(window.sensorPanel()->busHealthText().contains(QStringLiteral("retries")));
}

TEST_F(SimulatedRobotWindow, TheOdometerNeverDecreasesWhileNetDistanceFollowsReversing)
{
    window.simControls()->modeSwitch()->setCurrentIndex(1);
    ASSERT_TRUE(waitUntil([&] { return window.session().models().robot().mode() == RobotMode::Manual; }, 5000));
    const RobotState &robot = this->robot();
    qint64 lastOdometer = 0;
    bool decreased = false;
    QObject::connect(&robot, &RobotState::changed, [&] {
        decreased = decreased || robot.odometerMm() < lastOdometer;
        lastOdometer = robot.odometerMm();
    });
    window.teleop().press(DriveCommand::Forward);
    ASSERT_TRUE(waitUntil([&] { return robot.totalDistanceMm() > 60; }, 5000));
    window.teleop().releaseAll();
    spin(300);
    const qint64 forward = robot.totalDistanceMm();
    window.teleop().press(DriveCommand::Backward);
    ASSERT_TRUE(waitUntil([&] { return robot.totalDistanceMm() < forward - 40; }, 5000));
    window.teleop().releaseAll();
    spin(300);
    EXPECT_FALSE(decreased);
    EXPECT_GE(robot.odometerMm(), forward + (forward - robot.totalDistanceMm()));
    EXPECT_TRUE(window.sensorPanel()->odometerText().startsWith(QString::number(robot.odometerMm()) + QStringLiteral(" mm")));
}

TEST_F(SimulatedRobotWindow, SimulatorResetRobotLeavesTheModeSwitchWhereItWas)
{
    QComboBox *modeSwitch = window.simControls()->modeSwitch();
    modeSwitch->setCurrentIndex(1);
    ASSERT_TRUE(waitUntil([&] { return window.session().models().robot().mode() == RobotMode::Manual; }, 5000));
    EXPECT_EQ(modeSwitch->currentIndex(), 1);
    window.simControls()->resetButton()->click();
    // The reset robot reports its mode within a second (before, it came back
    // on autonomous within 0.5 s); the switch is on the robot and stays.
    EXPECT_FALSE(waitUntil([&] { return window.session().models().robot().mode() != RobotMode::Manual; }, 2000));
    EXPECT_EQ(modeSwitch->currentText(), QStringLiteral("manual"));
}

namespace {
// The simulated robot's true pose in the robot's map frame, as the estimate
// has it (pose/pose.hpp).
ronny::sim::MapPose trueMapPose(const SimLink &sim)
{
    return ronny::sim::RobotFrame(sim.maze()).toMapPose(sim.truePose());
}

double mmApart(const ronny::pose::Pose &estimate, const ronny::sim::MapPose &truth)
{
    return std::hypot(estimate.xMm - truth.xMm, estimate.yMm - truth.yMm);
}
} // namespace

TEST_F(SimulatedRobotWindow, TheMarkerFollowsTheTruePoseThroughManualDriving)
{
    ASSERT_EQ(ronny::sim::RobotFrame(sim()->maze()).north(), ronny::sim::GridDirection::North);
    window.simControls()->modeSwitch()->setCurrentIndex(1);
    ASSERT_TRUE(waitUntil([&] { return robot().mode() == RobotMode::Manual; }, 5000));
    // Twice real time: ten simulated seconds of driving in five; the drive
    // commands' 20 Hz still beats the robot's dead-man.
    sim()->setSpeed(2.0);
    const MapModel &map = window.session().models().map();
    const ronny::sim::MapPose start = trueMapPose(*sim());

    qint64 lastOdometer = 0;
    bool odometerDecreased = false;
    double worstMm = 0, farthestMm = 0, turnedDeg = 0;
    int samples = 0;
    const auto drive = [&](DriveCommand command, int simulatedMs) {
        window.teleop().press(command);
        QElapsedTimer clock;
        clock.start();
        while (clock.elapsed() < simulatedMs / 2) {
            spin(25);
            const auto &estimate = map.pose();
            const ronny::sim::MapPose truth = trueMapPose(*sim());
            ASSERT_TRUE(estimate.has_value()); // the mode report started it in the start area
            ++samples;
            worstMm = std::max(worstMm, mmApart(*estimate, truth));
            farthestMm = std::max(farthestMm, std::hypot(truth.xMm - start.xMm, truth.yMm - start.yMm));
            turnedDeg = std::max(turnedDeg, std::abs(ronny::pose::degreesBetween(start.headingDeg, truth.headingDeg)));
            odometerDecreased = odometerDecreased || robot().odometerMm() < lastOdometer;
            lastOdometer = robot().odometerMm();
        }
        window.teleop().releaseAll();
    };
    drive(DriveCommand::Forward, 2200);
    drive(DriveCommand::RotateLeft, 1000);
    drive(DriveCommand::RotateRight, 1000);
    drive(DriveCommand::Backward, 1400);
    drive(DriveCommand::ForwardRight, 700);
    drive(DriveCommand::RotateRight, 500);
    drive(DriveCommand::Forward, 1200);
    drive(DriveCommand::RotateLeft, 1000);
    drive(DriveCommand::Backward, 1000);
    spin(300);

    const ronny::sim::MapPose truth = trueMapPose(*sim());
    ASSERT_TRUE(map.pose().has_value());
    const ronny::pose::Pose estimate = *map.pose();
    std::printf("manual driving in the window: worst %.0f mm apart, %.0f mm from the start, turned up to %.0f deg; "
                "end: estimate (%.0f, %.0f) %.0f deg, true (%.0f, %.0f) %.0f deg\n",
                worstMm, farthestMm, turnedDeg, estimate.xMm, estimate.yMm, estimate.headingDeg.value_or(-1),
                truth.xMm, truth.yMm, truth.headingDeg);
    // The drive went somewhere and turned, so a marker left at the start
    // could not pass. (The station's own clock and the robot's differ by a
    // busy event loop here; the measurement against the truth at the moment
    // the bytes left the robot is tests/pose.)
    EXPECT_GT(samples, 100);
    EXPECT_GT(farthestMm, 480.0);
    EXPECT_GT(turnedDeg, 30.0);
    EXPECT_LT(worstMm, 400.0);
    EXPECT_LT(mmApart(estimate, truth), 100.0);
    ASSERT_TRUE(estimate.headingDeg.has_value());
    EXPECT_LT(std::abs(ronny::pose::degreesBetween(*estimate.headingDeg, truth.headingDeg)), 10.0);
    EXPECT_FALSE(odometerDecreased);
    // The panel shows the estimate's heading in degrees.
    EXPECT_TRUE(window.sensorPanel()->headingText().startsWith(
        QString::number(std::lround(*estimate.headingDeg) % 360) + QStringLiteral("°")))
        << window.sensorPanel()->headingText().toStdString();
}
