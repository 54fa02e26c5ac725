// Keys that must never drive, and the Stop, over a real pseudo-terminal:
// what the robot's side of the pty receives is the verdict. Driving is armed
// only while the map or the teleop pad has the focus; every other control
// keeps its keys; Esc (anywhere) and Space (armed) stop at once and send the
// stop (0xCB), as do minimising and closing the window while driving.
#include <QAbstractItemView>
#include <QComboBox>
#include <QSpinBox>
#include <QTest>

#include "tests/support/event_loop.hpp"
#include "tests/support/robot_frames.hpp"
#include "tests/support/station_over_pty.hpp"

using namespace ronny::link;
using namespace ronny::session;
using namespace ronny::test;
using namespace ronny::widgets;

namespace ronny::test {

namespace {
const char kStop = static_cast<char>(RONNY_HDR_STOP);
const char kForward = static_cast<char>(RONNY_HDR_DRIVE_FORWARD);

// Every key that drives when armed, pressed and released on `target`.
void pressEveryDriveKey(QWidget *target)
{
    for (Qt::Key key : {Qt::Key_Down, Qt::Key_Down, Qt::Key_Down, Qt::Key_Up, Qt::Key_Left, Qt::Key_Right,
                        Qt::Key_W, Qt::Key_A, Qt::Key_S, Qt::Key_D, Qt::Key_Q, Qt::Key_E}) {
        QTest::keyPress(target, key);
        QTest::keyRelease(target, key);
    }
}

// What was on its way (at most one drive command), then the stop, last.
::testing::AssertionResult endsWithTheStop(const QByteArray &sent)
{
    if (!sent.endsWith(kStop) || sent.count(kStop) != 1 || sent.count(kForward) > 1) {
        return ::testing::AssertionFailure() << "sent " << sent.toHex().toStdString();
    }
    return ::testing::AssertionSuccess();
}

void focus(QWidget *widget)
{
    widget->setFocus(Qt::TabFocusReason);
    ASSERT_TRUE(waitUntil([widget] { return widget->hasFocus(); })) << "could not focus the widget";
}
} // namespace

class KeyboardSafety : public StationOverPty {
protected:
    void SetUp() override
    {
        StationOverPty::SetUp();
        // Rows to move through in the inspector.
        for (int i = 0; i < 8; ++i) {
            robot->write(positionFrame(16, 16 - i));
        }
        ASSERT_TRUE(waitUntil([this] { return window->session().models().log().rowCount() >= 8; }));
    }
    // Holds W on the map until the robot sees it driving.
    void startDriving()
    {
        focus(window->mapPanel()->view());
        QTest::keyPress(window->mapPanel()->view(), Qt::Key_W);
        ASSERT_TRUE(sentWithin(150).contains(kForward));
    }
};

TEST_F(KeyboardSafety, ArrowsInTheInspectorMoveTheSelectionAndSendNothing)
{
    QAbstractItemView *table = window->protocolInspector()->table();
    window->dock(QStringLiteral("inspector"))->raise();
    focus(table);
    table->setCurrentIndex(table->model()->index(0, 0));
    EXPECT_FALSE(window->teleop().isArmed());
    for (int i = 0; i < 3; ++i) {
        QTest::keyClick(table, Qt::Key_Down);
    }
    EXPECT_EQ(table->currentIndex().row(), 3);
    pressEveryDriveKey(table);
    EXPECT_TRUE(sentWithin(300).isEmpty());
}

TEST_F(KeyboardSafety, KeysInTheSessionListSendNothing)
{
    window->dock(QStringLiteral("sessions"))->raise();
    focus(window->sessionList()->table());
    pressEveryDriveKey(window->sessionList()->table());
    EXPECT_TRUE(sentWithin(300).isEmpty());
}

TEST_F(KeyboardSafety, ArrowsInASpinBoxChangeItsValueAndSendNothing)
{
    auto *spin = new QSpinBox;
    spin->setRange(0, 100);
    spin->setValue(50);
    window->addStatusField(spin);
    focus(spin);
    QTest::keyClick(spin, Qt::Key_Up);
    QTest::keyClick(spin, Qt::Key_Up);
    EXPECT_EQ(spin->value(), 52);
    pressEveryDriveKey(spin);
    EXPECT_TRUE(sentWithin(300).isEmpty());
}

TEST_F(KeyboardSafety, KeysInTextFieldsAndCombosSendNothing)
{
    QLineEdit *kp = window->tuningPanel()->kpField()->edit();
    focus(kp);
    kp->clear();
    pressEveryDriveKey(kp);
    EXPECT_EQ(kp->text(), QStringLiteral("wasdqe"));
    QComboBox *buffer = window->sensorPlotPanel()->findChild<QComboBox *>();
    ASSERT_NE(buffer, nullptr);
    focus(buffer);
    const int before = buffer->currentIndex();
    QTest::keyClick(buffer, Qt::Key_Down);
    EXPECT_EQ(buffer->currentIndex(), before + 1);
    pressEveryDriveKey(window->connectionBar()->portBox());
    EXPECT_TRUE(sentWithin(300).isEmpty());
}

TEST_F(KeyboardSafety, TheTeleopPadArmsTheKeys)
{
    focus(window->teleopPad());
    EXPECT_TRUE(window->teleop().isArmed());
    QTest::keyPress(window->teleopPad(), Qt::Key_Up);
    const QByteArray sent = sentWithin(150);
    QTest::keyRelease(window->teleopPad(), Qt::Key_Up);
    EXPECT_TRUE(sent.contains(kForward));
}

TEST_F(KeyboardSafety, SpaceStopsAtOnceAndSendsTheStop)
{
    startDriving();
    QTest::keyClick(window->mapPanel()->view(), Qt::Key_Space);
    const QByteArray after = sentWithin(300);
    QTest::keyRelease(window->mapPanel()->view(), Qt::Key_W);
    // The held key no longer drives.
    EXPECT_TRUE(endsWithTheStop(after));
    EXPECT_FALSE(window->teleop().activeCommand().has_value());
}

TEST_F(KeyboardSafety, EscStopsFromAnyControl)
{
    // The pad's button held with the mouse, the focus moved on (a mouse
    // still held is the operator's), Esc in the inspector.
    QPushButton *forward = window->teleopPad()->button(DriveCommand::Forward);
    QTest::mousePress(forward, Qt::LeftButton);
    ASSERT_TRUE(sentWithin(150).contains(kForward));
    QTest::keyClick(window->protocolInspector()->table(), Qt::Key_Escape);
    const QByteArray after = sentWithin(300);
    QTest::mouseRelease(forward, Qt::LeftButton);
    EXPECT_TRUE(endsWithTheStop(after));
    EXPECT_TRUE(sentWithin(200).isEmpty());
}

TEST_F(KeyboardSafety, ThePadsStopButtonStops)
{
    startDriving();
    QTest::mouseClick(window->teleopPad()->stopButton(), Qt::LeftButton);
    const QByteArray after = sentWithin(300);
    QTest::keyRelease(window->mapPanel()->view(), Qt::Key_W);
    EXPECT_TRUE(endsWithTheStop(after));
}

TEST_F(KeyboardSafety, FocusLeavingTheDriveSurfacesStops)
{
    startDriving();
    focus(window->protocolInspector()->table());
    const QByteArray after = sentWithin(300);
    EXPECT_TRUE(endsWithTheStop(after));
    QTest::keyRelease(window->protocolInspector()->table(), Qt::Key_W);
    EXPECT_TRUE(sentWithin(200).isEmpty());
}

TEST_F(KeyboardSafety, MinimisingStops)
{
    startDriving();
    window->showMinimized();
    const QByteArray after = sentWithin(300);
    EXPECT_TRUE(endsWithTheStop(after));
    EXPECT_TRUE(sentWithin(200).isEmpty());
}

TEST_F(KeyboardSafety, ClosingTheWindowStops)
{
    startDriving();
    window->close();
    const QByteArray after = sentWithin(300);
    EXPECT_TRUE(endsWithTheStop(after));
}

TEST_F(KeyboardSafety, The2015DialectStopsSendingButHasNoStopCommand)
{
    window->session().close();
    window->session().setDialect(RONNY_DIALECT_2015);
    window->session().openSerial(robot->slavePath(), 115200);
    ASSERT_TRUE(waitUntil([this] { return window->session().link()->state() == LinkState::Open; }));
    startDriving();
    QTest::keyClick(window->mapPanel()->view(), Qt::Key_Space);
    const QByteArray after = sentWithin(300);
    QTest::keyRelease(window->mapPanel()->view(), Qt::Key_W);
    EXPECT_FALSE(after.contains(kStop));
    EXPECT_LE(after.count(kForward), 1);
    EXPECT_TRUE(sentWithin(200).isEmpty());
}

} // namespace ronny::test
