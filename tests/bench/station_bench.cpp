// Speed figures of the ground station. Prints figures; asserts
// nothing (timings depend on the machine).
//
//   station_bench [--cpu-seconds N] [--skip-cpu] [--only replay|plot|cpu|paint]
//
// 1. latency: bytes written into a pseudo-terminal -> map model updated
//    (the whole path: port, link thread, decoder, queued batch, model);
// 2. paint: one paint of the map widget with a full map and a long path;
// 3. GUI thread blocking: the longest gap of a 1 ms GUI-thread timer while
//    the link thread decodes a flood at ten times the robot's byte rate;
// 4. replay: loading and seeking in a 30-minute session; the sensor plot
//    redrawing a 30-minute session;
// 5. CPU: the station's own CPU use while `ronny sim --pty` (another process)
//    runs a live real-time autonomous mission against it, and while the
//    built-in simulated robot stands idle (link open, no mission), each with
//    the GUI thread's share and the repaints of the map and the plot.
#include <QApplication>
#include <QElapsedTimer>
#include <QEventLoop>
#include <QImage>
#include <QProcess>
#include <QTimer>
#include <algorithm>
#include <cstdio>
#include <random>
#include <ctime>

#include "link/monotonic_clock.hpp"
#include "link/port_watcher.hpp"
#include "station/main_window.hpp"
#include "tests/bench/plot_bench.hpp"
#include "tests/bench/replay_bench.hpp"
#include "tests/bench/station_load.hpp"
#include "tests/support/event_loop.hpp"
#include "tests/support/pty_pair.hpp"
#include "tests/support/robot_frames.hpp"
#include "tests/support/temporary_settings.hpp"
#include "widgets/map_panel.hpp"
#include "widgets/map_view.hpp"
#include "widgets/sensor_plot.hpp"
#include "widgets/sensor_plot_panel.hpp"

using namespace ronny::station;
using namespace ronny::link;
using namespace ronny::model;
using namespace ronny::widgets;
using namespace ronny::test;

namespace {

// Shows the window and opens its session on a serial port (a pty).
void showOpenOn(MainWindow &window, const QString &port)
{
    window.show();
    window.session().openSerial(port, 115200);
    waitUntil([&] { return window.session().link()->state() == LinkState::Open; });
}

struct Summary {
    double mean = 0, p50 = 0, p99 = 0, max = 0;
};

Summary summarize(std::vector<double> values)
{
    Summary s;
    if (values.empty()) {
        return s;
    }
    std::sort(values.begin(), values.end());
    for (double v : values) {
        s.mean += v;
    }
    s.mean /= static_cast<double>(values.size());
    s.p50 = values[values.size() / 2];
    s.p99 = values[std::min(values.size() - 1, values.size() * 99 / 100)];
    s.max = values.back();
    return s;
}

void print(const char *what, const Summary &s, const char *unit, const char *goal)
{
    std::printf("%-38s mean %7.3f  p50 %7.3f  p99 %7.3f  max %7.3f %s   (goal: %s)\n", what, s.mean, s.p50,
                s.p99, s.max, unit, goal);
    std::fflush(stdout);
}

// The calling thread's CPU time (the GUI thread when called from main).
double threadCpuSeconds()
{
    timespec now{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &now);
    return static_cast<double>(now.tv_sec) + static_cast<double>(now.tv_nsec) / 1e9;
}

// CPU use of the process and of the GUI thread while `window` runs for
// `seconds`, with the repaints the throttled widgets asked for.
void measureCpu(MainWindow &window, int seconds, const char *what, const char *goal)
{
    const int mapBefore = window.mapPanel()->view()->paintThrottle().flushCount();
    const int plotBefore = window.sensorPlotPanel()->plot()->paintThrottle().flushCount();
    const double cpuBefore = processCpuSeconds();
    const double guiBefore = threadCpuSeconds();
    QElapsedTimer wall;
    wall.start();
    QEventLoop loop;
    QTimer::singleShot(seconds * 1000, &loop, &QEventLoop::quit);
    loop.exec();
    const double cpu = processCpuSeconds() - cpuBefore;
    const double gui = threadCpuSeconds() - guiBefore;
    const double elapsed = static_cast<double>(wall.elapsed()) / 1000.0;
    const auto &totals = window.session().models().stats().totals();
    std::printf("station CPU %s: %.2f %% of one core, GUI thread %.2f %% "
                "(%.2f s CPU in %.1f s; %lld messages, %lld bytes; map repaints %.1f/s, plot %.1f/s)   (goal: %s)\n",
                what, 100.0 * cpu / elapsed, 100.0 * gui / elapsed, cpu, elapsed,
                static_cast<long long>(totals.messages), static_cast<long long>(totals.bytesIn),
                (window.mapPanel()->view()->paintThrottle().flushCount() - mapBefore) / elapsed,
                (window.sensorPlotPanel()->plot()->paintThrottle().flushCount() - plotBefore) / elapsed, goal);
    std::fflush(stdout);
}

// 1. Every sample writes one position frame (after a few odometry frames, as
// a moving robot sends them) and waits for the map model to change.
void benchLatency(int samples)
{
    PtyPair robot;
    TemporarySettings settings;
    MainWindow window(settings.settings());
    showOpenOn(window, robot.slavePath());

    std::vector<double> latenciesMs;
    int64_t writtenAt = 0;
    QEventLoop loop;
    std::mt19937 random(5);
    int sent = 0;
    std::function<void()> sendNext = [&] {
        const int x = 1 + sent % 31;
        const int y = 1 + (sent / 31) % 31;
        const QByteArray bytes = odometryFrame(5, 0) + odometryFrame(5, 0) + positionFrame(x, y);
        writtenAt = monotonicNs();
        robot.write(bytes);
        ++sent;
    };
    QObject::connect(&window.session().models().map(), &MapModel::changed, &loop, [&] {
        latenciesMs.push_back(static_cast<double>(monotonicNs() - writtenAt) / 1e6);
        if (static_cast<int>(latenciesMs.size()) >= samples) {
            loop.quit();
            return;
        }
        // A short random pause lets the window repaint between samples, as
        // it does live.
        QTimer::singleShot(static_cast<int>(random() % 4), sendNext);
    });
    QTimer::singleShot(0, sendNext);
    QTimer::singleShot(120000, &loop, &QEventLoop::quit);
    loop.exec();
    print("pty bytes -> map model updated", summarize(latenciesMs), "ms", "p99 < 5 ms");
}

// 2. A map full of squares of every kind, a long path, the robot.
void benchPaint(int frames)
{
    MapModel map;
    std::mt19937 random(11);
    for (int x = 0; x < MapModel::kSize; ++x) {
        for (int y = 0; y < MapModel::kSize; ++y) {
            (random() % 2) ? map.markDrivable(QPoint(x, y)) : map.markWall(QPoint(x, y));
        }
    }
    map.markGoal(QPoint(10, 10));
    // A 600-step walk from square to neighbouring square, as a robot drives.
    QPoint at(16, 16);
    const QPoint steps[] = {QPoint(-1, 0), QPoint(1, 0), QPoint(0, -1), QPoint(0, 1)};
    for (int i = 0; i < 600; ++i) {
        const QPoint next = at + steps[random() % 4];
        if (next.x() >= 8 && next.x() <= 24 && next.y() >= 8 && next.y() <= 24) {
            at = next;
            map.moveRobot(at);
        }
    }
    MapView view(map);
    view.resize(17 * 36, 17 * 36);
    QImage image(view.size(), QImage::Format_ARGB32_Premultiplied);
    std::vector<double> timesMs;
    for (int i = 0; i < frames; ++i) {
        QElapsedTimer timer;
        timer.start();
        view.render(&image);
        timesMs.push_back(static_cast<double>(timer.nsecsElapsed()) / 1e6);
    }
    print("map widget paint (612x612 px)", summarize(timesMs), "ms", "< 2 ms");

    // What odometry alone costs: the marker's region, not the grid.
    const QRegion marker(view.markerRect());
    timesMs.clear();
    for (int i = 0; i < frames; ++i) {
        QElapsedTimer timer;
        timer.start();
        view.render(&image, marker.boundingRect().topLeft(), marker);
        timesMs.push_back(static_cast<double>(timer.nsecsElapsed()) / 1e6);
    }
    print("map marker repaint (odometry only)", summarize(timesMs), "ms", "< 0.5 ms");
}

// 3. A GUI-thread timer every millisecond; its longest gap is the longest
// time the GUI thread was busy, here while a flood of frames is decoded.
void benchGuiBlocking(int seconds)
{
    PtyPair robot;
    TemporarySettings settings;
    MainWindow window(settings.settings());
    showOpenOn(window, robot.slavePath());

    const uint16_t mm[RONNY_IR_COUNT] = {100, 150, 200, 250, 600};
    QByteArray burst;
    for (int i = 0; i < 40; ++i) {
        burst += odometryFrame(3, 1) + relayFrame(mm) + squareFrame(5 + i % 20, 7) + wallFrame(6, 5 + i % 20) +
                 positionFrame(5 + i % 20, 7);
    }
    // Ten times the robot's 115200-baud byte rate: 115 kB/s in 10 ms bursts.
    const int bytesPer10Ms = 1152;
    std::vector<double> gapsMs;
    int64_t last = monotonicNs();
    QTimer heartbeat;
    heartbeat.setTimerType(Qt::PreciseTimer);
    QObject::connect(&heartbeat, &QTimer::timeout, [&] {
        const int64_t now = monotonicNs();
        gapsMs.push_back(static_cast<double>(now - last) / 1e6);
        last = now;
    });
    QTimer feeder;
    feeder.setTimerType(Qt::PreciseTimer);
    qsizetype offset = 0;
    QObject::connect(&feeder, &QTimer::timeout, [&] {
        QByteArray chunk;
        while (chunk.size() < bytesPer10Ms) {
            const QByteArray piece = burst.mid(offset % burst.size(), bytesPer10Ms - chunk.size());
            chunk += piece;
            offset += piece.size();
        }
        robot.write(chunk);
        robot.readAvailable();
    });
    heartbeat.start(1);
    feeder.start(10);
    QEventLoop loop;
    QTimer::singleShot(seconds * 1000, &loop, &QEventLoop::quit);
    loop.exec();
    feeder.stop();
    heartbeat.stop();
    const auto &totals = window.session().models().stats().totals();
    std::printf("  (decoded %lld messages, %lld bytes, %lld errors in %d s)\n",
                static_cast<long long>(totals.messages), static_cast<long long>(totals.bytesIn),
                static_cast<long long>(totals.errors[0] + totals.errors[1] + totals.errors[2]), seconds);
    print("GUI thread 1 ms timer gap under flood", summarize(gapsMs), "ms", "never > 16 ms");
}

// The port list is polled (Qt has no hot-plug signal) on the port watcher's
// own thread, because one poll is slow: what it costs there.
void benchPortPoll(int polls)
{
    std::vector<double> timesMs;
    qsizetype ports = 0;
    for (int i = 0; i < polls; ++i) {
        QElapsedTimer timer;
        timer.start();
        ports = PortWatcher::listPorts().size();
        timesMs.push_back(static_cast<double>(timer.nsecsElapsed()) / 1e6);
    }
    std::printf("  (%lld ports listed)\n", static_cast<long long>(ports));
    print("port list poll (off the GUI thread)", summarize(timesMs), "ms", "any: not on the GUI thread");
}

// 4. `ronny sim --pty` in its own process plays the robot in real time.
void benchCpu(int seconds)
{
    QProcess sim;
    sim.start(QStringLiteral(RONNY_CLI_PATH),
              {QStringLiteral("sim"), QStringLiteral("--maze"), QStringLiteral(RONNY_BENCH_MAZE), QStringLiteral("--pty")});
    if (!sim.waitForStarted(5000) || !sim.waitForReadyRead(5000)) {
        std::printf("CPU: could not start ronny sim (%s)\n", qPrintable(sim.errorString()));
        return;
    }
    const QString port = QString::fromLocal8Bit(sim.readLine()).trimmed();
    TemporarySettings settings;
    MainWindow window(settings.settings());
    window.resize(1200, 820);
    showOpenOn(window, port);

    measureCpu(window, seconds, "during a live mission on a pty", "< 2 %");
    sim.terminate();
    sim.waitForFinished(3000);
}

// 6. The built-in simulated robot, link open, standing in its start area.
void benchIdleSimulator(int seconds)
{
    TemporarySettings settings;
    MainWindow window(settings.settings());
    window.resize(1200, 820);
    window.show();
    if (!window.session().openSimulation(QStringLiteral(RONNY_BENCH_MAZE)) ||
        !waitUntil([&] { return window.session().link()->state() == LinkState::Open; })) {
        std::printf("CPU idle: the simulated robot did not start\n");
        return;
    }
    spin(1500); // past the units' start-up
    measureCpu(window, seconds, "idle on the simulator", "< 1 %");
}

} // namespace

int main(int argc, char **argv)
{
    if (!qEnvironmentVariableIsSet("QT_QPA_PLATFORM")) {
        qputenv("QT_QPA_PLATFORM", "offscreen");
    }
    QApplication app(argc, argv);
    int cpuSeconds = 60;
    bool cpu = true;
    QString only; // one group of figures: replay, plot, cpu or paint
    const QStringList args = QApplication::arguments();
    for (int i = 1; i < args.size(); ++i) {
        if (args[i] == QLatin1String("--skip-cpu")) {
            cpu = false;
        } else if (args[i] == QLatin1String("--only") && i + 1 < args.size()) {
            only = args[++i];
        } else if (args[i] == QLatin1String("--cpu-seconds") && i + 1 < args.size()) {
            cpuSeconds = std::max(1, args[++i].toInt());
        } else {
            std::fprintf(stderr, "usage: station_bench [--cpu-seconds N] [--skip-cpu] [--only replay|plot|cpu|paint]\n");
            return 2;
        }
    }
    if (only == QLatin1String("replay")) {
        benchReplaySeek(40);
        return 0;
    }
    if (only == QLatin1String("cpu")) {
        benchCpu(cpuSeconds);
        benchIdleSimulator(cpuSeconds);
        return 0;
    }
    if (only == QLatin1String("paint")) {
        benchPaint(2000);
        return 0;
    }
    if (only == QLatin1String("plot")) {
        benchSensorPlot(200);
        return 0;
    }
    benchLatency(2000);
    benchPaint(2000);
    benchGuiBlocking(5);
    benchPortPoll(50);
    benchReplaySeek(40);
    benchSensorPlot(200);
    if (cpu) {
        benchCpu(cpuSeconds);
        benchIdleSimulator(cpuSeconds);
    }
    return 0;
}
