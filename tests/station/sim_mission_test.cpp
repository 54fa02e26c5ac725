// End to end: the station connected to the in-process simulated robot runs a
// full autonomous mission; afterwards its map model shows the goal, the walls
// seen, and the robot back where it started.
#include <QElapsedTimer>
#include <gtest/gtest.h>

#include "event_loop.hpp"
#include "link/sim_link.hpp"
#include "station/main_window.hpp"
#include "temporary_settings.hpp"

using namespace ronny::link;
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
