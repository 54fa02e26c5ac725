// Driving with a gamepad over a real pseudo-terminal, SDL's virtual
// joystick as the gamepad: plugged in while the station runs, listed by
// name, driven with the dead-man held, released, unplugged; the bytes the
// robot's side receives are the verdict. Without SDL2 at build time the
// tests say they could not run.
#include <QAbstractItemView>
#include <QMenuBar>
#include <QTest>
#include <QTimer>
#include <random>

#include "tests/support/event_loop.hpp"
#include "tests/support/robot_frames.hpp"
#include "tests/support/station_over_pty.hpp"
#if RONNY_TEST_HAVE_SDL2
#include "tests/support/virtual_gamepad.hpp"
#endif

using namespace ronny::session;
using namespace ronny::test;

namespace ronny::test {

#if RONNY_TEST_HAVE_SDL2

namespace {
const char kGamepadStop = static_cast<char>(RONNY_HDR_STOP);
const char kGamepadForward = static_cast<char>(RONNY_HDR_DRIVE_FORWARD);

// Drive headers among `sent` (the stop is none).
qsizetype driveCommandsIn(const QByteArray &sent) { return sent.size() - sent.count(kGamepadStop); }
} // namespace

class GamepadOverPty : public StationOverPty {
protected:
    void SetUp() override
    {
        StationOverPty::SetUp();
        robot->write(manualFrame());
        ASSERT_TRUE(waitUntil([this] { return window->session().models().robot().mode() == model::RobotMode::Manual; }));
        pad = std::make_unique<VirtualGamepad>("Ronny test pad");
        ASSERT_TRUE(waitUntil([this] { return window->gamepad().gamepads().chosen().has_value(); }, 1000));
    }
    void TearDown() override
    {
        pad.reset();
        StationOverPty::TearDown();
    }
    // The dead-man held with the stick at rest: ready to drive.
    void holdDeadMan()
    {
        pad->setStick(0, 0);
        pad->setDeadMan(true);
        ASSERT_TRUE(waitUntil(
            [this] { return window->gamepad().state() == teleop::GamepadDriver::State::Ready; }, 1000));
    }
    void startDriving()
    {
        holdDeadMan();
        pad->setStick(0, 1);
        ASSERT_TRUE(sentWithin(150).contains(kGamepadForward));
    }
    QAction *menuEntry(const QString &text) const
    {
        for (QAction *action : window->menuBar()->findChildren<QAction *>()) {
            if (action->text() == text) {
                return action;
            }
        }
        return nullptr;
    }

    std::unique_ptr<VirtualGamepad> pad;
};

TEST_F(GamepadOverPty, PluggedInItIsListedInTheDriveMenuAndTheWindowSaysWhichButtonDrives)
{
    QAction *entry = menuEntry(QStringLiteral("Ronny test pad"));
    ASSERT_NE(entry, nullptr);
    EXPECT_TRUE(entry->isChecked());
    EXPECT_TRUE(window->gamepadStatus()->isVisible());
    EXPECT_TRUE(window->gamepadStatus()->text().contains(QStringLiteral("right shoulder button")))
        << window->gamepadStatus()->text().toStdString();
    pad->unplug();
    ASSERT_TRUE(waitUntil([this] { return menuEntry(QStringLiteral("Ronny test pad")) == nullptr; }, 1000));
    EXPECT_NE(menuEntry(QStringLiteral("No gamepad connected (plug one in to drive with it)")), nullptr);
    EXPECT_FALSE(window->gamepadStatus()->isVisible());
}

TEST_F(GamepadOverPty, TheStickDrivesAtTwentyHertzWhileTheDeadManIsHeldAndLettingGoStops)
{
    holdDeadMan();
    pad->setStick(0.1, 0.95);
    const QByteArray driving = sentWithin(1000);
    pad->setDeadMan(false);
    const QByteArray after = sentWithin(300);
    EXPECT_EQ(driving, QByteArray(driving.size(), kGamepadForward));
    EXPECT_GE(driving.size(), 17);
    EXPECT_LE(driving.size(), 21);
    // What was on its way, then the stop at once, then nothing.
    ASSERT_TRUE(after.endsWith(kGamepadStop)) << after.toHex().toStdString();
    EXPECT_EQ(after.count(kGamepadStop), 1);
    EXPECT_LE(after.size(), 2);
    EXPECT_TRUE(sentWithin(200).isEmpty());
}

TEST_F(GamepadOverPty, EachDirectionOfTheStickSendsItsCommand)
{
    const struct {
        double x, y;
        uint8_t header;
    } directions[] = {
        {0, 1, RONNY_HDR_DRIVE_FORWARD},       {0, -1, RONNY_HDR_DRIVE_BACKWARD},
        {-1, 0, RONNY_HDR_TURN_LEFT},          {1, 0, RONNY_HDR_TURN_RIGHT},
        {-0.7, 0.7, RONNY_HDR_DRIVE_FORWARD_LEFT}, {0.7, 0.7, RONNY_HDR_DRIVE_FORWARD_RIGHT},
    };
    holdDeadMan();
    for (const auto &direction : directions) {
        pad->setStick(direction.x, direction.y);
        const QByteArray sent = sentWithin(160);
        pad->setStick(0, 0);
        sentWithin(60);
        ASSERT_FALSE(sent.isEmpty()) << direction.x << "," << direction.y;
        EXPECT_EQ(sent, QByteArray(sent.size(), static_cast<char>(direction.header))) << direction.x << ","
                                                                                       << direction.y;
    }
    // Inside the dead zone: nothing.
    pad->setStick(0.2, 0.2);
    EXPECT_TRUE(sentWithin(200).isEmpty());
}

TEST_F(GamepadOverPty, NonsenseWithoutTheDeadManNeverDrives)
{
    // Axes jumping to their limits and beyond what a stick sends, the other
    // buttons flickering, every 10 ms for a second; the dead-man released.
    std::mt19937 random(28);
    std::uniform_int_distribution<int> axisValue(-32768, 32767);
    std::bernoulli_distribution flicker(0.5);
    QTimer nonsense;
    nonsense.setInterval(10);
    QObject::connect(&nonsense, &QTimer::timeout, [&] {
        for (int axis = 0; axis < 6; ++axis) {
            pad->setRawAxis(axis, flicker(random) ? axisValue(random) : (flicker(random) ? -32768 : 32767));
        }
        for (int button = 0; button < 15; ++button) {
            if (button != 10) { // the right shoulder: the dead-man
                pad->setButton(button, flicker(random));
            }
        }
    });
    nonsense.start();
    const QByteArray sent = sentWithin(1000);
    nonsense.stop();
    // The Stop button flickered among them: stops, never a drive command.
    EXPECT_EQ(driveCommandsIn(sent), 0) << sent.toHex().toStdString();
}

TEST_F(GamepadOverPty, AFlickeringDeadManWithTheStickPushedNeverDrives)
{
    pad->setStick(0, 1);
    QTimer flicker;
    flicker.setInterval(15);
    bool held = false;
    QObject::connect(&flicker, &QTimer::timeout, [&] { pad->setDeadMan(held = !held); });
    flicker.start();
    const QByteArray sent = sentWithin(800);
    flicker.stop();
    EXPECT_TRUE(sent.isEmpty()) << sent.toHex().toStdString();
}

TEST_F(GamepadOverPty, UnpluggedWhileDrivingItStopsAtOnce)
{
    startDriving();
    pad->unplug();
    const QByteArray after = sentWithin(300);
    ASSERT_TRUE(after.endsWith(kGamepadStop)) << after.toHex().toStdString();
    EXPECT_LE(driveCommandsIn(after), 1);
    EXPECT_TRUE(sentWithin(200).isEmpty());
}

TEST_F(GamepadOverPty, NothingInAutonomousMode)
{
    robot->write(autonomousFrame());
    ASSERT_TRUE(waitUntil([this] { return window->teleop().isBlocked(); }));
    // Not even ready: the gamepad drives in manual mode only.
    pad->setStick(0, 0);
    pad->setDeadMan(true);
    pad->setStick(0, 1);
    EXPECT_TRUE(sentWithin(500).isEmpty());
    EXPECT_TRUE(window->gamepadStatus()->text().contains(QStringLiteral("autonomous")));
}

// A robot that has not reported its mode yet: the gamepad sends nothing
// (the window says it waits for manual mode) until the robot says manual;
// then it drives once its stick has been back at the centre.
TEST_F(StationOverPty, TheGamepadWaitsForTheRobotToReportManualMode)
{
    ASSERT_EQ(window->session().models().robot().mode(), model::RobotMode::Unknown);
    VirtualGamepad pad("Ronny test pad");
    ASSERT_TRUE(waitUntil([this] { return window->gamepad().gamepads().chosen().has_value(); }, 1000));
    pad.setStick(0, 0);
    pad.setDeadMan(true);
    pad.setStick(0, 1);
    EXPECT_TRUE(sentWithin(500).isEmpty());
    EXPECT_TRUE(window->gamepadStatus()->text().contains(QStringLiteral("manual mode")))
        << window->gamepadStatus()->text().toStdString();
    robot->write(manualFrame());
    ASSERT_TRUE(waitUntil([this] { return window->session().models().robot().mode() == model::RobotMode::Manual; }));
    EXPECT_TRUE(sentWithin(300).isEmpty()) << "the stick was pushed before the mode came";
    pad.setStick(0, 0);
    ASSERT_TRUE(waitUntil([this] { return window->gamepad().state() == teleop::GamepadDriver::State::Ready; }, 1000));
    pad.setStick(0, 1);
    EXPECT_TRUE(sentWithin(150).contains(kGamepadForward));
    pad.setDeadMan(false);
    EXPECT_TRUE(sentWithin(200).endsWith(kGamepadStop));
}

TEST_F(GamepadOverPty, NothingUnlessArmedAndLosingTheFocusStops)
{
    startDriving();
    window->dock(QStringLiteral("inspector"))->raise();
    window->protocolInspector()->table()->setFocus();
    ASSERT_TRUE(waitUntil([this] { return !window->teleop().isArmed(); }));
    const QByteArray after = sentWithin(300);
    ASSERT_TRUE(after.endsWith(kGamepadStop)) << after.toHex().toStdString();
    EXPECT_LE(driveCommandsIn(after), 1);
    // Armed again with the stick still pushed: it must come back first.
    window->mapPanel()->view()->setFocus();
    ASSERT_TRUE(waitUntil([this] { return window->teleop().isArmed(); }));
    EXPECT_TRUE(sentWithin(300).isEmpty());
    pad->setStick(0, 0);
    sentWithin(30);
    pad->setStick(0, 1);
    EXPECT_TRUE(sentWithin(150).contains(kGamepadForward));
}

TEST_F(GamepadOverPty, TheStopButtonStops)
{
    startDriving();
    pad->setStopButton(true);
    const QByteArray after = sentWithin(300);
    ASSERT_TRUE(after.endsWith(kGamepadStop)) << after.toHex().toStdString();
    EXPECT_EQ(after.count(kGamepadStop), 1);
    EXPECT_TRUE(sentWithin(200).isEmpty());
}

TEST_F(GamepadOverPty, KeyboardAndGamepadNeverFight)
{
    QWidget *map = window->mapPanel()->view();
    QTest::keyPress(map, Qt::Key_W);
    ASSERT_TRUE(sentWithin(120).contains(kGamepadForward));
    // The gamepad acts last: it drives, the key still held is ignored.
    holdDeadMan();
    pad->setStick(1, 0);
    sentWithin(60);
    const QByteArray turning = sentWithin(400);
    EXPECT_FALSE(turning.isEmpty());
    EXPECT_EQ(turning, QByteArray(turning.size(), static_cast<char>(RONNY_HDR_TURN_RIGHT)));
    // The key released and pressed again acts last: the stick, still pushed
    // (and moving), is ignored ...
    QTest::keyRelease(map, Qt::Key_W);
    spin(60);
    QTest::keyPress(map, Qt::Key_W);
    sentWithin(60);
    pad->setStick(-1, 0);
    const QByteArray keyDrives = sentWithin(400);
    EXPECT_FALSE(keyDrives.isEmpty());
    EXPECT_EQ(keyDrives, QByteArray(keyDrives.size(), kGamepadForward));
    // ... also once the key is released, until the stick has been let go.
    QTest::keyRelease(map, Qt::Key_W);
    sentWithin(60);
    EXPECT_TRUE(sentWithin(300).isEmpty()) << "the ignored stick drove once the key was released";
    pad->setStick(0, 0);
    sentWithin(40);
    pad->setStick(0, -1);
    const QByteArray stickAgain = sentWithin(200);
    EXPECT_FALSE(stickAgain.isEmpty());
    EXPECT_EQ(stickAgain, QByteArray(stickAgain.size(), static_cast<char>(RONNY_HDR_DRIVE_BACKWARD)));
}

#else

TEST_F(StationOverPty, WithoutSdlTheDriveMenuSaysWhyThereAreNoGamepads)
{
    QAction *note = nullptr;
    for (QAction *action : window->menuBar()->findChildren<QAction *>()) {
        if (action->text().startsWith(QStringLiteral("No gamepads: this station was built without SDL2"))) {
            note = action;
        }
    }
    ASSERT_NE(note, nullptr);
    EXPECT_FALSE(note->isEnabled());
    EXPECT_TRUE(note->text().contains(QStringLiteral("libsdl2-dev")));
    EXPECT_FALSE(window->gamepadStatus()->isVisible());
    // The keys drive as ever.
    QTest::keyPress(window->mapPanel()->view(), Qt::Key_W);
    EXPECT_TRUE(sentWithin(120).contains(static_cast<char>(RONNY_HDR_DRIVE_FORWARD)));
    QTest::keyRelease(window->mapPanel()->view(), Qt::Key_W);
}

TEST(GamepadOverPty, VirtualJoystickTests)
{
    GTEST_SKIP() << "built without SDL2 2.0.14 or later (libsdl2-dev): the station's gamepad tests cannot run";
}

#endif

} // namespace ronny::test
