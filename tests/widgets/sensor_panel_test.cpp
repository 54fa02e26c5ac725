// The sensor panel shows the robot state in words.
#include <gtest/gtest.h>

#include "widgets/sensor_panel.hpp"

using namespace ronny::model;
using namespace ronny::widgets;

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
