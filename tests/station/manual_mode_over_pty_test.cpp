// A robot whose switch is on manual before the station connects (it sends
// its mode only when the switch moves): the station asks for the mission
// phase on opening, and the answer gives the mode, so Mode does not stay
// "not reported yet". The robot is `ronny sim --mode manual --pty`, the
// simulated firmware behind a real pseudo-terminal.
#include <gtest/gtest.h>

#include "station/main_window.hpp"
#include "tests/support/event_loop.hpp"
#include "tests/support/process_runner.hpp"
#include "tests/support/temporary_settings.hpp"

using namespace ronny::link;
using namespace ronny::model;
using namespace ronny::station;
using namespace ronny::test;

TEST(ManualModeOverPty, TheStationAsksAndShowsTheModeOfARobotAlreadyInManual)
{
    BackgroundProcess robot({RONNY_CLI_PROGRAM, "sim", "--maze", RONNY_TEST_MAZE_DIR "/01-straight.txt", "--mode",
                             "manual", "--pty"});
    ASSERT_TRUE(robot.started());
    const std::string port = robot.readLine(std::chrono::seconds(10));
    ASSERT_FALSE(port.empty());
    TemporarySettings settings;
    MainWindow window(settings.settings());
    window.show();
    window.session().openSerial(QString::fromStdString(port), 115200);
    ASSERT_TRUE(waitUntil([&] { return window.session().link() && window.session().link()->state() == LinkState::Open; }));
    ASSERT_TRUE(waitUntil([&] { return window.session().models().robot().mode() == RobotMode::Manual; }, 5000))
        << window.sensorPanel()->modeText().toStdString();
    EXPECT_EQ(window.sensorPanel()->modeText(), QStringLiteral("manual"));
    // What the station sent to get it: the request for the mission phase.
    const ProtocolLog &log = window.session().models().log();
    bool asked = false;
    for (int row = 0; row < log.rowCount(); ++row) {
        asked = asked || (log.entry(row).direction == ronny::recording::Direction::Sent &&
                          ProtocolLog::typeOf(log.entry(row).event) == QStringLiteral("request_mission_phase"));
    }
    EXPECT_TRUE(asked);
    EXPECT_TRUE(window.session().driveRefusal().isEmpty()) << window.session().driveRefusal().toStdString();
}
