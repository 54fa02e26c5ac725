// Endurance of the ground station: the simulated robot's traffic
// (tests/bench/station_load.hpp) through a pseudo-terminal at ten times the link's byte rate into the whole
// window, recording on, for a long time. Every 10 s it prints the resident
// memory and the station's CPU use (the feeding thread's own CPU left out).
// Memory must stay flat once the station's budgets are full (the sensor
// history's seconds, the inspector's rows, the queue to the GUI thread;
// docs/architecture.md, "Limits"): the goal is under 1 MB an hour of growth
// after the warm-up.
//
//   soak_bench [--seconds N] [--warmup N] [--history-seconds N] [--max-session-mb N]
//              [--max-growth-mib M] [--traffic waiting|mission]
//
// --seconds: how long (default 3600); --warmup: seconds before the memory
// that counts is taken (default 900: the default 600 s sensor history fills
// first); --history-seconds: a shorter sensor history, so a short run fills
// its budgets sooner; --max-session-mb: a smaller session file, so a short
// run changes files often (default the station's 256); --max-growth-mib: exit 1 when the memory grew more than
// this after the warm-up (the test command's short run uses it); --traffic:
// the robot waiting at its start (the default, as every figure before
// session 6) or an autonomous mission, a new one every 0.43 s at this rate
// (the station then has missions to follow: its tracker fills in 255 s).
#include <QApplication>
#include <QDir>
#include <QEventLoop>
#include <QTemporaryDir>
#include <QTimer>
#include <algorithm>
#include <cstdio>
#include <vector>

#include "station/main_window.hpp"
#include "tests/bench/station_load.hpp"
#include "tests/support/event_loop.hpp"
#include "tests/support/temporary_settings.hpp"

using namespace ronny::test;

namespace {

struct Options {
    int seconds = 3600;
    int warmup = 900;
    double historySeconds = 0; // 0: the station's default
    bool mission = false;      // --traffic mission
    double maxSessionMb = 0;   // 0: the station's default
    double maxGrowthMiB = -1;  // < 0: report only
};

struct Sample {
    double atS;
    double residentMiB;
};

// Least-squares slope of the samples, in MiB per hour.
double growthPerHour(const std::vector<Sample> &samples)
{
    if (samples.size() < 2) {
        return 0;
    }
    double meanT = 0, meanM = 0;
    for (const Sample &s : samples) {
        meanT += s.atS;
        meanM += s.residentMiB;
    }
    meanT /= static_cast<double>(samples.size());
    meanM /= static_cast<double>(samples.size());
    double covariance = 0, variance = 0;
    for (const Sample &s : samples) {
        covariance += (s.atS - meanT) * (s.residentMiB - meanM);
        variance += (s.atS - meanT) * (s.atS - meanT);
    }
    return variance > 0 ? covariance / variance * 3600.0 : 0;
}

int soak(const Options &options)
{
    const QByteArray traffic = options.mission ? missionTraffic(QStringLiteral(RONNY_BENCH_MAZE), 240)
                                               : waitingRobotTraffic(QStringLiteral(RONNY_BENCH_MAZE), 240);
    std::printf("traffic: %lld bytes of %s, fed at %.0f bytes/s (10x the link) for %d s\n",
                static_cast<long long>(traffic.size()),
                options.mission ? "an autonomous mission" : "240 s of the robot waiting at its start",
                10 * kLinkBytesPerSecond, options.seconds);
    QTemporaryDir sessions;
    PtyPair robot;
    TemporarySettings settings;
    ronny::station::MainWindow window(settings.settings());
    window.resize(1200, 820);
    window.show();
    if (options.historySeconds > 0) {
        window.session().models().history().setBufferSeconds(options.historySeconds);
    }
    if (options.maxSessionMb > 0) {
        ronny::link::RecordingLimits limits;
        limits.sessionBytes = static_cast<qint64>(options.maxSessionMb * (1 << 20));
        window.session().setRecordingLimits(limits);
    }
    window.session().setRecordingDirectory(sessions.path());
    window.session().openSerial(robot.slavePath(), 115200);
    waitUntil([&] { return window.session().link()->state() == ronny::link::LinkState::Open; });

    const double startResident = residentMiB();
    const double startCpu = processCpuSeconds();
    PacedFeeder feeder(robot, traffic, 10 * kLinkBytesPerSecond);
    std::vector<Sample> afterWarmup;
    double lastCpu = startCpu, lastFeederCpu = 0, peak = startResident;
    int elapsed = 0;
    std::printf("%6s %10s %10s %12s %12s %12s %6s\n", "s", "RSS MiB", "CPU %", "messages", "not shown", "recorded MB",
                "files");
    QEventLoop loop;
    QTimer sampler;
    QObject::connect(&sampler, &QTimer::timeout, &loop, [&] {
        elapsed += 10;
        const double resident = residentMiB();
        const double cpu = processCpuSeconds(), feederCpu = feeder.cpuSeconds();
        const double stationCpu = (cpu - lastCpu) - (feederCpu - lastFeederCpu);
        lastCpu = cpu;
        lastFeederCpu = feederCpu;
        peak = std::max(peak, resident);
        if (elapsed >= options.warmup) {
            afterWarmup.push_back({static_cast<double>(elapsed), resident});
        }
        const auto &totals = window.session().models().stats().totals();
        std::printf("%6d %10.1f %10.1f %12lld %12lld %12.1f %6lld\n", elapsed, resident, 10.0 * stationCpu,
                    static_cast<long long>(totals.messages),
                    static_cast<long long>(totals.droppedEvents),
                    static_cast<double>(folderBytes(sessions.path())) / 1e6,
                    static_cast<long long>(QDir(sessions.path()).entryList(QDir::Files).size()));
        std::fflush(stdout);
        if (elapsed >= options.seconds) {
            loop.quit();
        }
    });
    sampler.start(10000);
    loop.exec();
    feeder.stop();
    const double stationCpu = processCpuSeconds() - startCpu - feeder.cpuSeconds();

    std::printf("memory: %.1f MiB at the start, %.1f MiB peak, %.1f MiB at the end\n", startResident, peak,
                afterWarmup.empty() ? residentMiB() : afterWarmup.back().residentMiB);
    std::printf("station CPU: %.1f %% of one core on average (%.0f s in %d s)\n",
                100.0 * stationCpu / options.seconds, stationCpu, options.seconds);
    if (afterWarmup.size() < 2) {
        std::printf("too short for a figure after the %d s warm-up\n", options.warmup);
        return options.maxGrowthMiB >= 0 ? 1 : 0;
    }
    const double growth = afterWarmup.back().residentMiB - afterWarmup.front().residentMiB;
    const double highest = std::max_element(afterWarmup.begin(), afterWarmup.end(), [](auto &a, auto &b) {
                               return a.residentMiB < b.residentMiB;
                           })->residentMiB;
    std::printf("after the %d s warm-up: %+.2f MiB from %d s to %d s (highest %+.2f), trend %+.2f MiB/h   "
                "(goal: < 1 MB/h)\n",
                options.warmup, growth, static_cast<int>(afterWarmup.front().atS),
                static_cast<int>(afterWarmup.back().atS), highest - afterWarmup.front().residentMiB,
                growthPerHour(afterWarmup));
    if (options.maxGrowthMiB >= 0 && highest - afterWarmup.front().residentMiB > options.maxGrowthMiB) {
        std::printf("FAILED: memory grew by more than %.1f MiB after the warm-up\n", options.maxGrowthMiB);
        return 1;
    }
    return 0;
}

} // namespace

int main(int argc, char **argv)
{
    if (!qEnvironmentVariableIsSet("QT_QPA_PLATFORM")) {
        qputenv("QT_QPA_PLATFORM", "offscreen");
    }
    QApplication app(argc, argv);
    Options options;
    const QStringList args = QApplication::arguments();
    for (int i = 1; i < args.size(); i += 2) {
        if (i + 1 < args.size() && args[i] == QLatin1String("--traffic") &&
            (args[i + 1] == QLatin1String("waiting") || args[i + 1] == QLatin1String("mission"))) {
            options.mission = args[i + 1] == QLatin1String("mission");
            continue;
        }
        bool ok = i + 1 < args.size();
        const double value = ok ? args[i + 1].toDouble(&ok) : 0;
        if (ok && args[i] == QLatin1String("--seconds")) {
            options.seconds = static_cast<int>(value);
        } else if (ok && args[i] == QLatin1String("--warmup")) {
            options.warmup = static_cast<int>(value);
        } else if (ok && args[i] == QLatin1String("--history-seconds")) {
            options.historySeconds = value;
        } else if (ok && args[i] == QLatin1String("--max-session-mb")) {
            options.maxSessionMb = value;
        } else if (ok && args[i] == QLatin1String("--max-growth-mib")) {
            options.maxGrowthMiB = value;
        } else {
            std::fprintf(stderr, "usage: soak_bench [--seconds N] [--warmup N] [--history-seconds N] "
                                 "[--max-session-mb N] [--max-growth-mib M] [--traffic waiting|mission]\n");
            return 2;
        }
    }
    return soak(options);
}
