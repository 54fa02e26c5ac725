#include "tests/support/station_over_pty.hpp"

#include "session/command_frames.hpp"
#include "tests/support/event_loop.hpp"

namespace ronny::test {

void StationOverPty::SetUp()
{
    robot = std::make_unique<PtyPair>();
    window = std::make_unique<station::MainWindow>(settings.settings());
    window->resize(1100, 800);
    window->show();
    window->activateWindow();
    window->session().openSerial(robot->slavePath(), 115200);
    ASSERT_TRUE(waitUntil([this] { return window->session().link()->state() == link::LinkState::Open; }))
        << window->connectionBar()->statusText().toStdString();
    // The map has the keyboard focus, as after opening in the real program.
    window->mapPanel()->view()->setFocus();
    // The station's first words: asking the robot for its regulator settings
    // (0xCA) and its mission phase (0xCC).
    ASSERT_EQ(sentWithin(150), QByteArray("\xCA\xCC", 2));
    ASSERT_EQ(QByteArray("\xCA\xCC", 2), session::robotStateRequestFrames());
}

void StationOverPty::TearDown()
{
    window.reset();
    robot.reset();
}

QByteArray StationOverPty::sentWithin(int ms)
{
    QByteArray all;
    for (const TimedBytes &chunk : robot->collect(ms)) {
        all += chunk.bytes;
    }
    return all;
}

} // namespace ronny::test
