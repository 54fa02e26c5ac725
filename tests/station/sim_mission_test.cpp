// End to end: the station connected to the in-process simulated robot runs a
// full autonomous mission; afterwards its map model shows the goal, the walls
// seen, and the robot back where it started.
#include <QElapsedTimer>
#include <cmath>
#include <gtest/gtest.h>
#include <QtMath>

#include "link/sim_link.hpp"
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
    ASSERT_FALSE(map.path().isEmpty());
    // The mission begins on the start square (16,16), entered from the start
    // area south of it, and ends back in the start area.
    const QPoint startSquare(MapWindow::kStartCoordinate, MapWindow::kStartCoordinate);
    EXPECT_EQ(map.path().first(), startSquare);
    EXPECT_EQ(*map.robot(), startSquare + QPoint(1, 0)) << "robot at " << map.robot()->x() << "," << map.robot()->y();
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

TEST_F(SimulatedRobotWindow, TheModeSwitchShowsWhatTheRobotReportsAlsoAfterAReset)
{
    QComboBox *modeSwitch = window.simControls()->modeSwitch();
    modeSwitch->setCurrentIndex(1);
    ASSERT_TRUE(waitUntil([&] { return window.session().models().robot().mode() == RobotMode::Manual; }, 5000));
    EXPECT_EQ(modeSwitch->currentIndex(), 1);
    window.simControls()->resetButton()->click();
    // The reset robot starts with its switch on autonomous, and says so.
    ASSERT_TRUE(waitUntil([&] { return window.session().models().robot().mode() == RobotMode::Autonomous; }, 5000));
    EXPECT_EQ(modeSwitch->currentIndex(), 0);
    EXPECT_EQ(modeSwitch->currentText(), QStringLiteral("autonomous"));
}

namespace {
// The simulated robot's true pose in the robot's map frame (MapPose's units),
// for a maze whose start area lies south of its entrance on the file's grid.
MapPose trueMapPose(const SimLink &sim)
{
    const ronny::sim::RobotFrame frame(sim.maze());
    const ronny::sim::MapCoordinate origin = frame.toMap(ronny::sim::Square{0, 0});
    const ronny::sim::Pose pose = sim.truePose();
    const double side = PoseEstimate::kSquareMm;
    // World heading: 0 east, clockwise; map heading: 0 north, counter-clockwise.
    const double heading = -(pose.heading * 180.0 / M_PI + 90.0);
    return MapPose{QPointF(origin.x + pose.position.y / side - 0.5, origin.y + pose.position.x / side - 0.5),
                   normalisedDegrees(heading)};
}

double squaresApart(QPointF a, QPointF b) { return std::hypot(a.x() - b.x(), a.y() - b.y()); }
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
    const QPointF start = trueMapPose(*sim()).cell;

    qint64 lastOdometer = 0;
    bool odometerDecreased = false;
    double worstSquares = 0, farthestSquares = 0, turnedDeg = 0;
    int samples = 0;
    const auto drive = [&](DriveCommand command, int simulatedMs) {
        window.teleop().press(command);
        QElapsedTimer clock;
        clock.start();
        while (clock.elapsed() < simulatedMs / 2) {
            spin(25);
            const auto estimate = map.pose();
            const MapPose truth = trueMapPose(*sim());
            if (!estimate) {
                // No odometry yet: the robot has not moved.
                EXPECT_LT(squaresApart(start, truth.cell), 0.1);
                continue;
            }
            ++samples;
            worstSquares = std::max(worstSquares, squaresApart(estimate->cell, truth.cell));
            farthestSquares = std::max(farthestSquares, squaresApart(start, truth.cell));
            const double off = std::abs(std::remainder(truth.headingDeg, 360.0));
            turnedDeg = std::max(turnedDeg, off);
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

    const MapPose truth = trueMapPose(*sim());
    ASSERT_TRUE(map.pose().has_value());
    const MapPose estimate = *map.pose();
    std::printf("manual driving: worst %.2f squares apart, %.2f squares from the start, turned up to %.0f deg; "
                "end: estimate (%.2f, %.2f) %.0f deg, true (%.2f, %.2f) %.0f deg\n",
                worstSquares, farthestSquares, turnedDeg, estimate.cell.x(), estimate.cell.y(), estimate.headingDeg,
                truth.cell.x(), truth.cell.y(), truth.headingDeg);
    // The drive went somewhere and turned, so a marker left at the start
    // could not pass.
    EXPECT_GT(samples, 100);
    EXPECT_GT(farthestSquares, 1.2);
    EXPECT_GT(turnedDeg, 30.0);
    EXPECT_LT(worstSquares, 1.0);
    EXPECT_LT(squaresApart(estimate.cell, truth.cell), 1.0);
    EXPECT_LT(std::abs(std::remainder(estimate.headingDeg - truth.headingDeg, 360.0)), 20.0);
    EXPECT_FALSE(odometerDecreased);
    // The panel shows the estimate's heading in degrees.
    EXPECT_TRUE(window.sensorPanel()->headingText().startsWith(
        QString::number(std::lround(estimate.headingDeg) % 360) + QStringLiteral("°")))
        << window.sensorPanel()->headingText().toStdString();
}
