// Tuning from the window: each valid input sends exactly the library's frame;
// each invalid one sends nothing and says why beside the field; what was
// sent is remembered.
#include <QTest>

#include "tests/support/event_loop.hpp"
#include "tests/support/robot_frames.hpp"
#include "tests/support/station_over_pty.hpp"

using namespace ronny::test;
using namespace ronny::widgets;

namespace {
void enterAndSend(TuningField *field, const QString &text)
{
    field->edit()->setText(text);
    QTest::mouseClick(field->sendButton(), Qt::LeftButton);
}
} // namespace

TEST_F(StationOverPty, ValidTuningInputSendsTheExactFrames)
{
    TuningPanel *panel = window->tuningPanel();
    enterAndSend(panel->kpField(), QStringLiteral("3200"));
    EXPECT_EQ(sentWithin(150), packedFrame([](uint8_t *b, size_t c) { return ronny_pack_set_kp(b, c, 100); }));
    enterAndSend(panel->kdField(), QStringLiteral("4640"));
    EXPECT_EQ(sentWithin(150), packedFrame([](uint8_t *b, size_t c) { return ronny_pack_set_kd(b, c, 145); }));
    enterAndSend(panel->kpField(), QStringLiteral("8160"));
    EXPECT_EQ(sentWithin(150), packedFrame([](uint8_t *b, size_t c) { return ronny_pack_set_kp(b, c, 255); }));
    enterAndSend(panel->trimField(), QStringLiteral("-5"));
    EXPECT_EQ(sentWithin(150), packedFrame([](uint8_t *b, size_t c) { return ronny_pack_set_motor_trim(b, c, -5); }));
    enterAndSend(panel->trimField(), QStringLiteral("127"));
    EXPECT_EQ(sentWithin(150), packedFrame([](uint8_t *b, size_t c) { return ronny_pack_set_motor_trim(b, c, 127); }));
    QTest::mouseClick(panel->calibrateButton(), Qt::LeftButton);
    EXPECT_EQ(sentWithin(150), packedFrame(ronny_pack_calibrate_tape_sensor));
    // Return in the field sends as well.
    panel->kdField()->edit()->setText(QStringLiteral("64"));
    QTest::keyClick(panel->kdField()->edit(), Qt::Key_Return);
    EXPECT_EQ(sentWithin(150), packedFrame([](uint8_t *b, size_t c) { return ronny_pack_set_kd(b, c, 2); }));
}

TEST_F(StationOverPty, InvalidTuningInputSendsNothing)
{
    TuningPanel *panel = window->tuningPanel();
    const std::vector<std::pair<TuningField *, QString>> cases = {
        {panel->kpField(), QStringLiteral("3201")}, {panel->kpField(), QStringLiteral("-32")},
        {panel->kpField(), QStringLiteral("8192")}, {panel->kdField(), QStringLiteral("abc")},
        {panel->kdField(), QString()},              {panel->trimField(), QStringLiteral("128")},
        {panel->trimField(), QStringLiteral("-129")}, {panel->trimField(), QStringLiteral("1.5")},
    };
    for (const auto &[field, text] : cases) {
        enterAndSend(field, text);
        EXPECT_TRUE(sentWithin(120).isEmpty()) << text.toStdString();
        EXPECT_FALSE(field->message().isEmpty()) << text.toStdString();
        EXPECT_FALSE(field->message().startsWith(QStringLiteral("sends"))) << text.toStdString();
    }
}

TEST_F(StationOverPty, SentTuningValuesAreRemembered)
{
    TuningPanel *panel = window->tuningPanel();
    enterAndSend(panel->kpField(), QStringLiteral("3232"));
    enterAndSend(panel->trimField(), QStringLiteral("-7"));
    enterAndSend(panel->kdField(), QStringLiteral("77")); // refused: not remembered
    sentWithin(100);
    const auto next = settings.reopen();
    EXPECT_EQ(next->tuning().kp, QStringLiteral("3232"));
    EXPECT_EQ(next->tuning().trim, QStringLiteral("-7"));
    EXPECT_EQ(next->tuning().kd, QStringLiteral("4640"));
    EXPECT_EQ(next->lastPort(), robot->slavePath());
    EXPECT_EQ(next->lastBaud(), 115200);
}

TEST_F(StationOverPty, TheRobotsReportIsShownAndSentValuesWaitForIt)
{
    TuningPanel *panel = window->tuningPanel();
    EXPECT_EQ(panel->robotText(ronny::model::TuningValue::Kp), QStringLiteral("robot: unknown"));
    robot->write(packedFrame([](uint8_t *b, size_t c) { return ronny_pack_regulator_settings(b, c, 100, 145, -5); }));
    ASSERT_TRUE(waitUntil([&] { return panel->robotText(ronny::model::TuningValue::Trim) == QStringLiteral("robot: -5"); }));
    EXPECT_EQ(panel->robotText(ronny::model::TuningValue::Kp), QStringLiteral("robot: 3200"));
    EXPECT_EQ(panel->robotText(ronny::model::TuningValue::Kd), QStringLiteral("robot: 4640"));

    enterAndSend(panel->kpField(), QStringLiteral("3232"));
    sentWithin(100);
    EXPECT_EQ(panel->robotText(ronny::model::TuningValue::Kp),
              QStringLiteral("robot: 3232 (sent, not yet confirmed; robot reported 3200)"));
    robot->write(packedFrame([](uint8_t *b, size_t c) { return ronny_pack_regulator_settings(b, c, 101, 145, -5); }));
    ASSERT_TRUE(waitUntil([&] { return panel->robotText(ronny::model::TuningValue::Kp) == QStringLiteral("robot: 3232"); }));
    const QStringList log = panel->logText().split(QLatin1Char('\n'));
    ASSERT_EQ(log.size(), 4) << panel->logText().toStdString();
    EXPECT_TRUE(log[0].endsWith(QStringLiteral("asked the robot for its settings")));
    EXPECT_TRUE(log[1].endsWith(QStringLiteral("robot reports KP 3200, KD 4640, trim -5")));
    EXPECT_TRUE(log[2].endsWith(QStringLiteral("sent KP 3232")));
    EXPECT_TRUE(log[3].endsWith(QStringLiteral("robot reports KP 3232, KD 4640, trim -5")));
}
