// The station under a flood, and what recording costs on disk. Prints
// figures; asserts nothing (they depend on the machine).
//
//   flood_bench [--seconds N]
//
// 1. Flood: the simulated robot's mission traffic written into a pty as fast
//    as it takes it, into the whole window with recording on, for N seconds
//    (default 20). The GUI's longest gap (a 1 ms GUI-thread timer; goal
//    under 100 ms), the bytes taken, the messages not shown (the queue to the
//    GUI thread is capped; docs/architecture.md, "Limits"), and the resident
//    memory before, at its peak during, and after the flood; and the GUI
//    thread's longest tasks and what it spent its time on, in its own CPU
//    time (gui_task_timer.hpp).
// 2. Recording overhead: bytes on disk per byte received, with the link full
//    (11,520 bytes/s of mission traffic; goal under 10 % overhead), and at
//    the rate a real mission sends.
#include <QApplication>
#include <QEventLoop>
#include <QTemporaryDir>
#include <QTimer>
#include <algorithm>
#include <cstdio>
#include <vector>

#include "link/monotonic_clock.hpp"
#include "station/main_window.hpp"
#include "tests/bench/gui_task_timer.hpp"
#include "tests/bench/station_load.hpp"
#include "tests/support/event_loop.hpp"
#include "tests/support/temporary_settings.hpp"

using namespace ronny::test;

namespace {

// The window, open on a pty, recording into a folder of its own.
struct Station {
    QTemporaryDir sessions;
    PtyPair robot;
    TemporarySettings settings;
    ronny::station::MainWindow window{settings.settings()};

    Station()
    {
        window.resize(1200, 820);
        window.show();
        window.session().setRecordingDirectory(sessions.path());
        window.session().openSerial(robot.slavePath(), 115200);
        waitUntil([&] { return window.session().link()->state() == ronny::link::LinkState::Open; });
    }
    const ronny::model::TrafficCounters &totals() { return window.session().models().stats().totals(); }
};

// Runs the event loop for `ms`, calling `every100Ms` ten times a second.
template <typename F>
void runFor(int ms, F every100Ms)
{
    QEventLoop loop;
    QTimer tick;
    QObject::connect(&tick, &QTimer::timeout, &loop, every100Ms);
    tick.start(100);
    QTimer::singleShot(ms, &loop, &QEventLoop::quit);
    loop.exec();
}

void flood(const QByteArray &traffic, int seconds, GuiTaskTimer &tasks)
{
    Station station;
    runFor(2000, [] {});
    const double before = residentMiB();
    double peak = before;
    std::vector<double> gapsMs;
    int64_t last = ronny::link::monotonicNs();
    QTimer heartbeat;
    heartbeat.setTimerType(Qt::PreciseTimer);
    QObject::connect(&heartbeat, &QTimer::timeout, [&] {
        const int64_t now = ronny::link::monotonicNs();
        gapsMs.push_back(static_cast<double>(now - last) / 1e6);
        last = now;
    });
    heartbeat.start(1);
    tasks.setTiming(true);
    int64_t written = 0;
    {
        PacedFeeder feeder(station.robot, traffic, 0);
        runFor(seconds * 1000, [&] { peak = std::max(peak, residentMiB()); });
        feeder.stop();
        written = feeder.bytesWritten();
    }
    heartbeat.stop();
    tasks.setTiming(false);
    // What was taken is decoded and shown (or counted as not shown) first.
    runFor(3000, [&] { peak = std::max(peak, residentMiB()); });
    const double after = residentMiB();
    std::printf("flood: %.2f MB/s into the pty for %d s (%.0f times the link's byte rate); %lld messages, "
                "%lld not shown\n",
                static_cast<double>(written) / seconds / 1e6, seconds,
                static_cast<double>(written) / seconds / kLinkBytesPerSecond,
                static_cast<long long>(station.totals().messages),
                static_cast<long long>(station.totals().droppedEvents));
    std::sort(gapsMs.begin(), gapsMs.end());
    const auto over = [&](double ms) {
        return static_cast<long long>(gapsMs.end() - std::upper_bound(gapsMs.begin(), gapsMs.end(), ms));
    };
    std::printf("GUI thread gaps under the flood: longest %.1f ms, p99 %.1f ms, p99.9 %.1f ms; %lld over 16 ms, "
                "%lld over 100 ms of %zu   (goal: longest < 100 ms)\n",
                gapsMs.empty() ? 0.0 : gapsMs.back(), gapsMs.empty() ? 0.0 : gapsMs[gapsMs.size() * 99 / 100],
                gapsMs.empty() ? 0.0 : gapsMs[gapsMs.size() * 999 / 1000], over(16), over(100), gapsMs.size());
    std::printf("memory: %.1f MiB before the flood, %.1f MiB at its peak, %.1f MiB 3 s after it   "
                "(goal: bounded)\n",
                before, peak, after);
    std::printf("GUI thread's tasks under the flood (a long gap is a long task, or a short one preempted):\n");
    tasks.print(stdout);
    std::printf("recorded: %.1f MB on disk for %.1f MB received\n",
                static_cast<double>(folderBytes(station.sessions.path())) / 1e6,
                static_cast<double>(station.totals().bytesIn) / 1e6);
    std::fflush(stdout);
}

void recordingOverhead(const char *what, const QByteArray &traffic, double bytesPerSecond, int seconds,
                       const char *goal)
{
    Station station;
    {
        PacedFeeder feeder(station.robot, traffic, bytesPerSecond);
        runFor(seconds * 1000, [] {});
        feeder.stop();
    }
    runFor(500, [] {}); // the last bytes reach the file
    const double received = static_cast<double>(station.totals().bytesIn);
    const double onDisk = static_cast<double>(folderBytes(station.sessions.path()));
    std::printf("recording overhead %s (%.0f bytes/s for %d s): %.0f bytes on disk for %.0f received, "
                "%+.1f %%, %.0f bytes/s on disk   (goal: %s)\n",
                what, bytesPerSecond, seconds, onDisk, received, received > 0 ? 100.0 * (onDisk / received - 1) : 0.0,
                onDisk / seconds, goal);
    std::fflush(stdout);
}

} // namespace

int main(int argc, char **argv)
{
    if (!qEnvironmentVariableIsSet("QT_QPA_PLATFORM")) {
        qputenv("QT_QPA_PLATFORM", "offscreen");
    }
    GuiTaskTimer app(argc, argv);
    int seconds = 20;
    const QStringList args = QApplication::arguments();
    if (args.size() == 3 && args[1] == QLatin1String("--seconds") && args[2].toInt() > 0) {
        seconds = args[2].toInt();
    } else if (args.size() != 1) {
        std::fprintf(stderr, "usage: flood_bench [--seconds N]\n");
        return 2;
    }
    const double missionSeconds = 240;
    const QByteArray traffic = missionTraffic(QStringLiteral(RONNY_BENCH_MAZE), missionSeconds);
    std::printf("traffic: %lld bytes of a %.0f s simulated mission (%.0f bytes/s)\n",
                static_cast<long long>(traffic.size()), missionSeconds, traffic.size() / missionSeconds);
    flood(traffic, seconds, app);
    recordingOverhead("at the link rate", traffic, kLinkBytesPerSecond, seconds, "< 10 %");
    recordingOverhead("at a mission's own rate", traffic, traffic.size() / missionSeconds, seconds, "-");
    return 0;
}
