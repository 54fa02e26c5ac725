// A Stop holds, whatever the platform's key auto-repeat does, over a real
// pseudo-terminal. Under Xvfb, X11 repeats a held key as a release and a
// press every 40 ms that Qt does not mark as auto-repeat; the tests send
// exactly that. Issue seen: S held on the map, the STOP button clicked: the
// wire showed the stop (0xCB), then 17 more drive_backward commands.
#include <QAbstractItemView>
#include <QTest>
#include <QTimer>
#include <algorithm>
#include <functional>

#include "link/monotonic_clock.hpp"
#include "tests/support/event_loop.hpp"
#include "tests/support/robot_frames.hpp"
#include "tests/support/station_over_pty.hpp"

using namespace ronny::session;
using namespace ronny::test;

namespace ronny::test {

namespace {
const char kStopByte = static_cast<char>(RONNY_HDR_STOP);
const char kBackwardByte = static_cast<char>(RONNY_HDR_DRIVE_BACKWARD);
const char kForwardByte = static_cast<char>(RONNY_HDR_DRIVE_FORWARD);

// X11's auto-repeat of one held key on one widget, while it runs.
class XAutoRepeat {
public:
    XAutoRepeat(QWidget *target, Qt::Key key, int periodMs = 40)
    {
        timer_.setInterval(periodMs);
        QObject::connect(&timer_, &QTimer::timeout, [target, key] {
            QTest::keyRelease(target, key);
            QTest::keyPress(target, key);
        });
        timer_.start();
    }

private:
    QTimer timer_;
};

// The ways a person or the station stops, each while S is held on the map.
struct StopPath {
    const char *name;
    bool sendsTheStop;
    std::function<void(station::MainWindow &, PtyPair &)> stop;
};

void focusAndWait(QWidget *widget)
{
    widget->setFocus(Qt::OtherFocusReason);
    ASSERT_TRUE(waitUntil([widget] { return widget->hasFocus(); }));
}

std::vector<StopPath> stopPaths()
{
    return {
        {"the STOP button", true,
         [](station::MainWindow &window, PtyPair &) {
             QTest::mouseClick(window.teleopPad()->stopButton(), Qt::LeftButton);
         }},
        {"Space", true,
         [](station::MainWindow &window, PtyPair &) { QTest::keyClick(window.mapPanel()->view(), Qt::Key_Space); }},
        {"Esc", true,
         [](station::MainWindow &window, PtyPair &) { QTest::keyClick(window.mapPanel()->view(), Qt::Key_Escape); }},
        {"the Drive menu's Stop", true,
         [](station::MainWindow &window, PtyPair &) {
             for (QAction *action : window.findChildren<QAction *>()) {
                 if (action->text() == QStringLiteral("&Stop")) {
                     action->trigger();
                     return;
                 }
             }
             ADD_FAILURE() << "no Drive > Stop";
         }},
        // The focus to the inspector and back to the map.
        {"focus loss", true,
         [](station::MainWindow &window, PtyPair &) {
             window.dock(QStringLiteral("inspector"))->raise();
             focusAndWait(window.protocolInspector()->table());
             focusAndWait(window.mapPanel()->view());
         }},
        // The robot's switch to autonomous and back (the same path as a lost
        // link: driving blocked, then allowed again).
        {"autonomous mode and back", false,
         [](station::MainWindow &window, PtyPair &robot) {
             robot.write(autonomousFrame());
             ASSERT_TRUE(waitUntil([&window] { return window.teleop().isBlocked(); }));
             // What went out before the station had read the switch was sent
             // while driving was allowed (a 0xC4 in 2 of 3 runs on a loaded
             // machine); what this path checks comes after.
             robot.collect(20);
             robot.write(manualFrame());
             ASSERT_TRUE(waitUntil([&window] { return !window.teleop().isBlocked(); }));
         }},
    };
}
} // namespace

class HeldThroughStop : public StationOverPty {};

TEST_F(HeldThroughStop, AKeyHeldThroughAnyStopIsIgnoredUntilReleasedAndPressedAgain)
{
    for (const StopPath &path : stopPaths()) {
        SCOPED_TRACE(path.name);
        QWidget *map = window->mapPanel()->view();
        focusAndWait(map);
        QTest::keyPress(map, Qt::Key_S);
        QByteArray sent;
        {
            XAutoRepeat repeat(map, Qt::Key_S);
            ASSERT_TRUE(sentWithin(200).contains(kBackwardByte));
            path.stop(*window, *robot);
            // The platform goes on repeating S for a second.
            sent = sentWithin(1000);
        }
        const qsizetype stopAt = sent.indexOf(kStopByte);
        if (path.sendsTheStop) {
            ASSERT_GE(stopAt, 0) << "no stop: " << sent.toHex().toStdString();
            EXPECT_EQ(sent.count(kStopByte), 1);
            // What was on its way before the stop, at most one; nothing after it.
            EXPECT_LE(stopAt, 1) << sent.toHex().toStdString();
            EXPECT_EQ(sent.mid(stopAt + 1).count(kBackwardByte), 0) << sent.toHex().toStdString();
        } else {
            // What went out while the robot's report was on its way, at most
            // one, at the start; nothing after it.
            EXPECT_EQ(sent.mid(1).count(kBackwardByte), 0) << sent.toHex().toStdString();
        }
        EXPECT_FALSE(window->teleop().activeCommand().has_value());
        // Released and pressed again: S drives again.
        QTest::keyRelease(map, Qt::Key_S);
        EXPECT_TRUE(sentWithin(100).isEmpty());
        QTest::keyPress(map, Qt::Key_S);
        EXPECT_TRUE(sentWithin(120).contains(kBackwardByte));
        QTest::keyRelease(map, Qt::Key_S);
        sentWithin(80);
    }
}

TEST_F(HeldThroughStop, XAutoRepeatStillDrivesAtTwentyHertz)
{
    QWidget *map = window->mapPanel()->view();
    QTest::keyPress(map, Qt::Key_W);
    std::vector<TimedBytes> chunks;
    {
        XAutoRepeat repeat(map, Qt::Key_W); // 25 Hz
        chunks = robot->collect(1000);
    }
    QTest::keyRelease(map, Qt::Key_W);
    std::vector<int64_t> times;
    for (const TimedBytes &chunk : chunks) {
        for (char byte : chunk.bytes) {
            EXPECT_EQ(byte, kForwardByte);
            times.push_back(chunk.atNs);
        }
    }
    // One at once and one per 50 ms: 21 in the second; at the 25 Hz repeat
    // it would be 26.
    EXPECT_GE(times.size(), 17u);
    EXPECT_LE(times.size(), 21u);
    std::vector<double> gapsMs;
    for (size_t i = 1; i < times.size(); ++i) {
        gapsMs.push_back((times[i] - times[i - 1]) / 1e6);
    }
    ASSERT_FALSE(gapsMs.empty());
    std::sort(gapsMs.begin(), gapsMs.end());
    EXPECT_NEAR(gapsMs[gapsMs.size() / 2], 50.0, 8.0);
    // After the release at most what was on its way.
    EXPECT_LE(sentWithin(150).size(), 1);
}

TEST_F(HeldThroughStop, RepeatedPressesWithoutReleasesDriveAtTwentyHertz)
{
    // Other platforms repeat with presses alone, some not marked either.
    QWidget *map = window->mapPanel()->view();
    QTest::keyPress(map, Qt::Key_D);
    QTimer repeat;
    repeat.setInterval(30);
    QObject::connect(&repeat, &QTimer::timeout, [map] { QTest::keyPress(map, Qt::Key_D); });
    repeat.start();
    const QByteArray sent = sentWithin(1000);
    repeat.stop();
    QTest::keyRelease(map, Qt::Key_D);
    EXPECT_EQ(sent, QByteArray(sent.size(), static_cast<char>(RONNY_HDR_TURN_RIGHT)));
    EXPECT_GE(sent.size(), 17);
    EXPECT_LE(sent.size(), 21);
}

TEST_F(HeldThroughStop, ThePadsButtonHeldThroughAStopDoesNotDriveOn)
{
    QPushButton *forward = window->teleopPad()->button(DriveCommand::Forward);
    QTest::mousePress(forward, Qt::LeftButton);
    ASSERT_TRUE(sentWithin(150).contains(kForwardByte));
    QTest::keyClick(window->mapPanel()->view(), Qt::Key_Escape);
    const QByteArray after = sentWithin(400);
    QTest::mouseRelease(forward, Qt::LeftButton);
    EXPECT_LE(after.indexOf(kStopByte), 1);
    EXPECT_EQ(after.mid(after.indexOf(kStopByte) + 1), QByteArray());
}

} // namespace ronny::test
