// Manual driving over a real pseudo-terminal pair: held keys give the drive
// headers at 20 Hz, release and focus loss stop them at once, autonomous
// mode blocks them, typing in a text field never drives.
#include <QLineEdit>
#include <QTest>
#include <algorithm>

#include "link/monotonic_clock.hpp"
#include "tests/support/event_loop.hpp"
#include "tests/support/robot_frames.hpp"
#include "tests/support/station_over_pty.hpp"
#include "widgets/palette_colours.hpp"

using namespace ronny::link;
using namespace ronny::session;
using namespace ronny::model;
using namespace ronny::station;
using namespace ronny::test;
using namespace ronny::widgets;

namespace {
// Every byte of every chunk, with the chunk's arrival time.
std::vector<int64_t> arrivalTimes(const std::vector<TimedBytes> &chunks, uint8_t header, int *others)
{
    std::vector<int64_t> times;
    for (const TimedBytes &chunk : chunks) {
        for (char byte : chunk.bytes) {
            if (static_cast<uint8_t>(byte) == header) {
                times.push_back(chunk.atNs);
            } else {
                ++*others;
            }
        }
    }
    return times;
}

QWidget *keyTarget(MainWindow &window) { return window.mapPanel()->view(); }
} // namespace

TEST_F(StationOverPty, HeldKeyRepeatsTheDriveHeaderAtTwentyHertz)
{
    QTest::keyPress(keyTarget(*window), Qt::Key_W);
    const auto chunks = robot->collect(1000);
    const int64_t releasedAt = monotonicNs();
    QTest::keyRelease(keyTarget(*window), Qt::Key_W);
    const auto after = robot->collect(300);

    int others = 0;
    const auto times = arrivalTimes(chunks, RONNY_HDR_DRIVE_FORWARD, &others);
    EXPECT_EQ(others, 0);
    // One at once plus one every 50 ms: 21 in a second, within tolerance.
    EXPECT_GE(times.size(), 17u);
    EXPECT_LE(times.size(), 23u);
    std::vector<double> gapsMs;
    for (size_t i = 1; i < times.size(); ++i) {
        gapsMs.push_back((times[i] - times[i - 1]) / 1e6);
    }
    ASSERT_FALSE(gapsMs.empty());
    std::sort(gapsMs.begin(), gapsMs.end());
    EXPECT_NEAR(gapsMs[gapsMs.size() / 2], 50.0, 10.0);

    // Release stops it at once: nothing written after the release.
    for (const TimedBytes &chunk : after) {
        EXPECT_LT(chunk.atNs, releasedAt + 15'000'000) << "bytes arrived after the key was released";
    }
    EXPECT_LE(after.size(), 1u);
}

TEST_F(StationOverPty, EachKeySendsItsOwnHeader)
{
    const std::vector<std::pair<Qt::Key, uint8_t>> keys = {
        {Qt::Key_W, RONNY_HDR_DRIVE_FORWARD},      {Qt::Key_Up, RONNY_HDR_DRIVE_FORWARD},
        {Qt::Key_S, RONNY_HDR_DRIVE_BACKWARD},     {Qt::Key_Down, RONNY_HDR_DRIVE_BACKWARD},
        {Qt::Key_A, RONNY_HDR_TURN_LEFT},          {Qt::Key_Left, RONNY_HDR_TURN_LEFT},
        {Qt::Key_D, RONNY_HDR_TURN_RIGHT},         {Qt::Key_Right, RONNY_HDR_TURN_RIGHT},
        {Qt::Key_Q, RONNY_HDR_DRIVE_FORWARD_LEFT}, {Qt::Key_E, RONNY_HDR_DRIVE_FORWARD_RIGHT},
    };
    for (const auto &[key, header] : keys) {
        QTest::keyPress(keyTarget(*window), key);
        const QByteArray sent = sentWithin(120);
        QTest::keyRelease(keyTarget(*window), key);
        sentWithin(60);
        ASSERT_FALSE(sent.isEmpty()) << "key " << key;
        EXPECT_EQ(sent, QByteArray(sent.size(), static_cast<char>(header))) << "key " << key;
    }
}

TEST_F(StationOverPty, LastPressedKeyDrivesAndReleaseFallsBack)
{
    QTest::keyPress(keyTarget(*window), Qt::Key_W);
    sentWithin(80);
    QTest::keyPress(keyTarget(*window), Qt::Key_D);
    const QByteArray turning = sentWithin(150);
    QTest::keyRelease(keyTarget(*window), Qt::Key_D);
    sentWithin(20);
    const QByteArray forward = sentWithin(150);
    QTest::keyRelease(keyTarget(*window), Qt::Key_W);
    EXPECT_TRUE(turning.contains(static_cast<char>(RONNY_HDR_TURN_RIGHT)));
    EXPECT_FALSE(forward.isEmpty());
    EXPECT_EQ(forward, QByteArray(forward.size(), static_cast<char>(RONNY_HDR_DRIVE_FORWARD)));
}

TEST_F(StationOverPty, AutonomousModeBlocksDriving)
{
    robot->write(autonomousFrame());
    ASSERT_TRUE(waitUntil([this] { return window->session().models().robot().mode() == RobotMode::Autonomous; }));
    EXPECT_TRUE(window->teleop().isBlocked());
    EXPECT_TRUE(window->teleopPad()->statusText().contains(QStringLiteral("autonomous")));
    EXPECT_FALSE(window->teleopPad()->button(DriveCommand::Forward)->isEnabled());

    QTest::keyPress(keyTarget(*window), Qt::Key_W);
    EXPECT_TRUE(sentWithin(400).isEmpty());
    QTest::keyRelease(keyTarget(*window), Qt::Key_W);

    // Manual mode again: driving works again (with a fresh key press: a
    // person's comes later after the release than an auto-repeat's).
    robot->write(manualFrame());
    ASSERT_TRUE(waitUntil([this] { return !window->teleop().isBlocked(); }));
    spin(ronny::teleop::HeldInputs::kRepeatPairMs + 20);
    QTest::keyPress(keyTarget(*window), Qt::Key_W);
    EXPECT_FALSE(sentWithin(120).isEmpty());
    QTest::keyRelease(keyTarget(*window), Qt::Key_W);
}

TEST_F(StationOverPty, AutonomousModeStopsAKeyAlreadyHeld)
{
    QTest::keyPress(keyTarget(*window), Qt::Key_W);
    EXPECT_FALSE(sentWithin(100).isEmpty());
    robot->write(autonomousFrame());
    ASSERT_TRUE(waitUntil([this] { return window->teleop().isBlocked(); }));
    sentWithin(20); // what was already on its way
    EXPECT_TRUE(sentWithin(300).isEmpty());
    QTest::keyRelease(keyTarget(*window), Qt::Key_W);
}

TEST_F(StationOverPty, TypingInATextFieldNeverDrives)
{
    QLineEdit *field = window->tuningPanel()->kpField()->edit();
    field->setFocus();
    field->clear();
    QTest::keyClicks(field, QStringLiteral("wasdqe"));
    QTest::keyPress(field, Qt::Key_W);
    EXPECT_TRUE(sentWithin(300).isEmpty());
    QTest::keyRelease(field, Qt::Key_W);
    EXPECT_EQ(field->text(), QStringLiteral("wasdqew"));

    QLineEdit *port = window->connectionBar()->portBox()->lineEdit();
    port->setFocus();
    QTest::keyPress(port, Qt::Key_D);
    EXPECT_TRUE(sentWithin(200).isEmpty());
    QTest::keyRelease(port, Qt::Key_D);
}

TEST_F(StationOverPty, LosingFocusStopsAtOnce)
{
    QTest::keyPress(keyTarget(*window), Qt::Key_W);
    EXPECT_FALSE(sentWithin(120).isEmpty());
    QEvent deactivate(QEvent::WindowDeactivate);
    QApplication::sendEvent(window.get(), &deactivate);
    sentWithin(15);
    EXPECT_TRUE(sentWithin(300).isEmpty());
    EXPECT_FALSE(window->teleop().activeCommand().has_value());
}

TEST_F(StationOverPty, OnScreenButtonsDriveWhilePressed)
{
    QPushButton *button = window->teleopPad()->button(DriveCommand::RotateLeft);
    QTest::mousePress(button, Qt::LeftButton);
    const QByteArray sent = sentWithin(300);
    QTest::mouseRelease(button, Qt::LeftButton);
    sentWithin(15);
    EXPECT_GE(sent.size(), 5);
    EXPECT_EQ(sent, QByteArray(sent.size(), static_cast<char>(RONNY_HDR_TURN_LEFT)));
    EXPECT_TRUE(sentWithin(200).isEmpty());
}

TEST_F(StationOverPty, DrivingArmedIsShownOnTheMapAndOnThePad)
{
    MapView *map = window->mapPanel()->view();
    TeleopPad *pad = window->teleopPad();
    const QColor armed = armedColour(window->palette());
    // The armed border: the armed colour along each widget's edges.
    const auto bordered = [&armed](QWidget *widget) {
        const QImage image = widget->grab().toImage();
        const QPoint edges[] = {{image.width() / 2, 1},
                                {image.width() / 2, image.height() - 2},
                                {1, image.height() / 2},
                                {image.width() - 2, image.height() / 2}};
        int found = 0;
        for (const QPoint &point : edges) {
            found += image.pixelColor(point) == armed;
        }
        return found;
    };
    map->setFocus(Qt::TabFocusReason);
    ASSERT_TRUE(waitUntil([&] { return window->teleop().isArmed(); }));
    EXPECT_EQ(bordered(map), 4);
    EXPECT_EQ(bordered(pad), 4);
    window->connectionBar()->portBox()->setFocus(Qt::TabFocusReason);
    ASSERT_TRUE(waitUntil([&] { return !window->teleop().isArmed(); }));
    EXPECT_EQ(bordered(map), 0);
    EXPECT_EQ(bordered(pad), 0);
    pad->setFocus(Qt::TabFocusReason);
    ASSERT_TRUE(waitUntil([&] { return window->teleop().isArmed(); }));
    EXPECT_EQ(bordered(map), 4);
    EXPECT_EQ(bordered(pad), 4);
    // In autonomous mode the keys drive nothing: no border, focus or not.
    robot->write(autonomousFrame());
    ASSERT_TRUE(waitUntil([&] { return window->teleop().isBlocked(); }));
    map->setFocus(Qt::TabFocusReason);
    spin(50);
    EXPECT_EQ(bordered(map), 0);
    EXPECT_EQ(bordered(pad), 0);
}
