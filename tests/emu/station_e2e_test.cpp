// The ground station end to end on the emulated robot: `ronny emu --pty`
// (the real images on emulated chips), the station's window opened on that
// pseudo-terminal (offscreen), the W key held down: the robot in the
// emulated world drives forward, as the emulator's report shows, and the
// station hears the robot (its readings arrive).
#include <QApplication>
#include <QDir>
#include <QElapsedTimer>
#include <QSettings>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTest>
#include <gtest/gtest.h>

#include <chrono>
#include <csignal>
#include <fstream>
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>
#include <poll.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include "main_window.hpp"

extern char **environ;

namespace {

using namespace ronny::station;

// `ronny emu ... --pty` in the background, its stdout on a pipe.
class EmulatorProcess {
public:
    explicit EmulatorProcess(const std::vector<std::string> &args)
    {
        int out[2];
        if (::pipe(out) != 0)
            return;
        posix_spawn_file_actions_t actions;
        posix_spawn_file_actions_init(&actions);
        posix_spawn_file_actions_adddup2(&actions, out[1], STDOUT_FILENO);
        posix_spawn_file_actions_addclose(&actions, out[0]);
        std::vector<char *> argv;
        for (const std::string &arg : args)
            argv.push_back(const_cast<char *>(arg.c_str()));
        argv.push_back(nullptr);
        if (posix_spawn(&pid_, argv[0], &actions, nullptr, argv.data(), environ) != 0)
            pid_ = -1;
        posix_spawn_file_actions_destroy(&actions);
        ::close(out[1]);
        out_ = out[0];
    }
    ~EmulatorProcess()
    {
        stop();
        if (out_ >= 0)
            ::close(out_);
    }

    std::string firstLine(int timeoutMs)
    {
        std::string line;
        QElapsedTimer clock;
        clock.start();
        while (clock.elapsed() < timeoutMs) {
            pollfd entry{out_, POLLIN, 0};
            if (::poll(&entry, 1, 50) <= 0)
                continue;
            char c;
            if (::read(out_, &c, 1) != 1)
                break;
            if (c == '\n')
                return line;
            line += c;
        }
        return {};
    }

    // SIGTERM; the exit status (-1 when it did not exit normally).
    int stop()
    {
        if (pid_ <= 0)
            return status_;
        ::kill(pid_, SIGTERM);
        int status = 0;
        ::waitpid(pid_, &status, 0);
        pid_ = -1;
        status_ = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
        return status_;
    }

private:
    pid_t pid_ = -1;
    int out_ = -1;
    int status_ = -1;
};

void spin(int ms)
{
    QElapsedTimer clock;
    clock.start();
    while (clock.elapsed() < ms)
        QApplication::processEvents(QEventLoop::AllEvents, 10);
}

bool waitUntil(const std::function<bool()> &done, int timeoutMs)
{
    QElapsedTimer clock;
    clock.start();
    while (!done() && clock.elapsed() < timeoutMs)
        QApplication::processEvents(QEventLoop::AllEvents, 10);
    return done();
}

TEST(StationOnEmulatedRobot, AHeldKeyDrivesTheRobot)
{
    const std::string report = std::string(RONNY_EMU_WORK_DIR) + "/station_e2e_report.json";
    std::remove(report.c_str());
    EmulatorProcess emulator({RONNY_CLI_PROGRAM, "emu", "--maze", std::string(RONNY_EMU_MAZE_DIR) + "/01-straight.txt",
                              "--mode", "manual", "--pty", "--report", report});
    const std::string pty = emulator.firstLine(20000);
    ASSERT_FALSE(pty.empty()) << "ronny emu printed no pseudo-terminal";

    QTemporaryDir settingsDir;
    StationSettings settings(
        std::make_unique<QSettings>(QDir(settingsDir.path()).filePath("station.ini"), QSettings::IniFormat));
    MainWindow window(settings);
    window.resize(1100, 800);
    window.show();
    window.activateWindow();
    window.openSerial(QString::fromStdString(pty), 115200);
    ASSERT_TRUE(waitUntil([&] { return window.link() && window.link()->state() == LinkState::Open; }, 5000));
    window.mapPanel()->view()->setFocus();
    // The robot talks: the station receives its bytes (sensor relays, the mode).
    const auto received = [&] { return window.models().stats().totals().bytesIn; };
    ASSERT_TRUE(waitUntil([&] { return received() > 0; }, 15000)) << "nothing from the emulated robot";

    QTest::keyPress(window.mapPanel()->view(), Qt::Key_W);
    spin(5000);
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

int main(int argc, char **argv)
{
    qputenv("QT_QPA_PLATFORM", "offscreen");
    QStandardPaths::setTestModeEnabled(true);
    QApplication app(argc, argv);
    ::testing::InitGoogleTest(&argc, argv);
    return RUN_ALL_TESTS();
}
