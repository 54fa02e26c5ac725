// The ground station end to end on the emulated robot: `ronny emu --pty`
// (the real images on emulated chips), the station's window opened on that
// pseudo-terminal (offscreen), the W key held down: the robot in the
// emulated world drives forward, as the emulator's report shows, and the
// station hears the robot (its readings arrive).
#include <QDir>
#include <QSettings>
#include <QTemporaryDir>
#include <QTest>
#include <gtest/gtest.h>

#include <chrono>
#include <fstream>
#include <memory>
#include <string>

#include <nlohmann/json.hpp>

#include "station/main_window.hpp"
#include "tests/support/event_loop.hpp"
#include "tests/support/process_runner.hpp"

namespace {

using namespace ronny::link;
using namespace ronny::station;
using ronny::test::spin;
using ronny::test::waitUntil;

TEST(StationOnEmulatedRobot, AHeldKeyDrivesTheRobot)
{
    const std::string report = std::string(RONNY_EMU_WORK_DIR) + "/station_e2e_report.json";
    std::remove(report.c_str());
    ronny::test::BackgroundProcess emulator({RONNY_CLI_PROGRAM, "emu", "--maze", std::string(RONNY_EMU_MAZE_DIR) + "/01-straight.txt",
                              "--mode", "manual", "--pty", "--report", report});
    const std::string pty = emulator.readLine(std::chrono::seconds(20));
    ASSERT_FALSE(pty.empty()) << "ronny emu printed no pseudo-terminal";

    QTemporaryDir settingsDir;
    StationSettings settings(
        std::make_unique<QSettings>(QDir(settingsDir.path()).filePath("station.ini"), QSettings::IniFormat));
    MainWindow window(settings);
    window.resize(1100, 800);
    window.show();
    window.activateWindow();
    window.session().openSerial(QString::fromStdString(pty), 115200);
    ASSERT_TRUE(waitUntil([&] { return window.session().link() && window.session().link()->state() == LinkState::Open; }, 5000));
    window.mapPanel()->view()->setFocus();
    // The robot talks: the station receives its bytes (sensor relays, the mode).
    const auto received = [&] { return window.session().models().stats().totals().bytesIn; };
    ASSERT_TRUE(waitUntil([&] { return received() > 0; }, 15000)) << "nothing from the emulated robot";

    // Held for 2 s: at the manual top speed (about 0.5 m/s) the robot stays
    // well short of the goal's wall six squares ahead even when the
    // emulator keeps real time (held 5 s, it reached the wall: 2.5 m).
    QTest::keyPress(window.mapPanel()->view(), Qt::Key_W);
    spin(2000);
    QTest::keyRelease(window.mapPanel()->view(), Qt::Key_W);
    spin(500);
    EXPECT_EQ(emulator.stop(), 0) << "ronny-emu stops cleanly on SIGTERM";

    std::ifstream in(report);
    ASSERT_TRUE(in.good()) << "no report from ronny-emu";
    const nlohmann::json result = nlohmann::json::parse(in);
    EXPECT_TRUE(result.at("crash").is_null()) << result.dump();
    EXPECT_GT(result.at("forward_mm").get<double>(), 40.0) << "W drives forward: " << result.dump();
    EXPECT_EQ(result.at("collisions").get<int>(), 0) << result.dump();
}

} // namespace
