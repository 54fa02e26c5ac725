// The sensor panel shows the robot state in words.
#include <QEvent>
#include <gtest/gtest.h>

#include "model/map_model.hpp"
#include "tests/support/event_loop.hpp"
#include "widgets/sensor_panel.hpp"

using namespace ronny::model;
using namespace ronny::widgets;
using namespace ronny::test;

TEST(SensorPanel, ShowsDistancesModeOdometryAndTape)
{
    RobotState state;
    SensorPanel panel(state);
    panel.resize(380, 420);
    EXPECT_EQ(panel.drawing()->distanceText(RONNY_IR_FRONT), QStringLiteral("no reading yet"));
    EXPECT_EQ(panel.modeText(), QStringLiteral("not reported yet"));
    EXPECT_EQ(panel.tapeFoundText(), QStringLiteral("not yet"));

    state.setDistances({120, RONNY_IR_BELOW_RANGE, 300, RONNY_IR_ABOVE_RANGE, 640});
    state.setMode(RobotMode::Autonomous);
    state.addOdometry(250, 0);
    state.addOdometry(1000, 0);
    state.noteTapeFound();
    state.noteTapeFound();
    state.setTapeReference(131);

    EXPECT_EQ(panel.drawing()->distanceText(RONNY_IR_LEFT_REAR), QStringLiteral("120 mm"));
    EXPECT_EQ(panel.drawing()->distanceText(RONNY_IR_LEFT_FRONT), QStringLiteral("below range (< 71 mm)"));
    EXPECT_EQ(panel.drawing()->distanceText(RONNY_IR_RIGHT_REAR), QStringLiteral("above range (> 304 mm)"));
    EXPECT_EQ(panel.drawing()->distanceText(RONNY_IR_FRONT), QStringLiteral("640 mm"));
    EXPECT_EQ(panel.modeText(), QStringLiteral("autonomous"));
    EXPECT_EQ(panel.distanceDrivenText(), QStringLiteral("1250 mm (1.25 m)"));
    EXPECT_EQ(panel.tapeFoundText(), QStringLiteral("yes (2 times)"));
    EXPECT_EQ(panel.tapeReferenceText(), QStringLiteral("131"));
}

TEST(SensorPanel, ShowsTheOdometerBesideNetDistanceAndTheBusHealth)
{
    RobotState state;
    SensorPanel panel(state);
    EXPECT_EQ(panel.busHealthText(), QStringLiteral("not reported"));
    state.addOdometry(100, 0);
    state.addOdometry(-30, 0);
    EXPECT_EQ(panel.distanceDrivenText(), QStringLiteral("70 mm (0.07 m)"));
    EXPECT_EQ(panel.odometerText(), QStringLiteral("130 mm (0.13 m)"));
    state.setBusHealth({3, 258, 0, 65535});
    EXPECT_EQ(panel.busHealthText(), QStringLiteral("3 lost arbitration, 258 retries, 0 dropped, 65535 UART overruns"));
}

TEST(SensorPanel, StaleValuesAreGreyedWithTheirAge)
{
    RobotState state;
    LinkHealth health;
    SensorPanel panel(state);
    panel.followHealth(health);
    EXPECT_FALSE(panel.showsStale());
    health.linkOpened(0);
    health.bytesArrived(100);
    health.tick(2300);
    EXPECT_TRUE(panel.showsStale());
    EXPECT_EQ(panel.staleText(), QStringLiteral("Not current: the link is quiet; the last message came 2.2 s ago."));
    EXPECT_FALSE(panel.drawing()->isEnabled());
    health.bytesArrived(2400);
    EXPECT_FALSE(panel.showsStale());
    EXPECT_TRUE(panel.drawing()->isEnabled());
}

TEST(SensorPanel, ShowsTheDeadReckonedHeadingInDegrees)
{
    RobotState state;
    MapModel map;
    SensorPanel panel(state);
    panel.followPose(map);
    EXPECT_EQ(panel.headingText(), QStringLiteral("not known yet"));
    // The estimate adds a third of a message's turn, still in the sensor
    // unit (pose/pose_estimator.hpp): 90 and 2.
    map.addOdometry(10, 90);
    EXPECT_EQ(panel.headingText(), QStringLiteral("92° (west)"));
    map.addOdometry(10, 0);
    EXPECT_EQ(panel.headingText(), QStringLiteral("90° (west)"));
    map.addOdometry(10, -135);
    EXPECT_EQ(panel.headingText(), QStringLiteral("313° (north-east)"));
    // The 2015 robot's odometry in manual mode: which way it faces is unknown.
    map.apply(ronny::Msg<RONNY_MSG_MANUAL_MODE>{}, 1.0);
    map.apply(ronny::Msg<RONNY_MSG_MANUAL_MODE>{}, 1.1); // the same again: a restart
    ronny::Msg<RONNY_MSG_ODOMETRY_2015> drive;
    drive.distance_mm = 100;
    map.apply(drive, 1.2);
    EXPECT_TRUE(panel.headingText().startsWith(QStringLiteral("unknown"))) << panel.headingText().toStdString();
}

TEST(SensorPanel, TheDrawingRepaintsForNewDistancesOnlyNotForOdometry)
{
    RobotState state;
    SensorPanel panel(state);
    const PaintThrottle &throttle = panel.drawing()->paintThrottle();
    for (int i = 0; i < 50; ++i) {
        state.addOdometry(3, 1);
    }
    spin(60);
    EXPECT_EQ(throttle.flushCount(), 0);
    state.setDistances({100, 200, 300, 400, 500});
    state.setDistances({100, 200, 300, 400, 510});
    ASSERT_TRUE(waitUntil([&] { return throttle.flushCount() == 1; }, 1000));
    spin(60);
    EXPECT_EQ(throttle.flushCount(), 1) << "two changes within 33 ms: one repaint";
}

namespace {
// Counts the requests to lay out a widget or any widget inside it.
class LayoutRequests : public QObject {
public:
    explicit LayoutRequests(QWidget &top)
    {
        top.installEventFilter(this);
        for (QWidget *child : top.findChildren<QWidget *>()) {
            child->installEventFilter(this);
        }
    }
    int count = 0;

protected:
    bool eventFilter(QObject *, QEvent *event) override
    {
        count += event->type() == QEvent::LayoutRequest;
        return false;
    }
};
} // namespace

TEST(SensorPanel, ANewDistanceDrivenDoesNotLayThePanelOutAgain)
{
    RobotState state;
    SensorPanel panel(state);
    panel.show();
    state.addOdometry(1000, 0);
    spin(30);
    const LayoutRequests requests(panel);
    for (int i = 0; i < 40; ++i) {
        state.addOdometry(3, 0);
        spin(0);
    }
    spin(30);
    EXPECT_EQ(panel.odometerText(), QStringLiteral("1120 mm (1.12 m)"));
    EXPECT_EQ(requests.count, 0) << "a text of the same length asked for a new layout";
}
