// The station under a flood, and what recording costs on disk. Prints
// figures; asserts nothing (they depend on the machine).
//
//   flood_bench [--seconds N]
//
// 1. Flood: the simulated robot's traffic while it waits at its start
//    (waitingRobotTraffic, tests/bench/station_load.hpp) written into a pty as fast
//    as it takes it, into the whole window with recording on, for N seconds
//    (default 20). The GUI's longest gap (a 1 ms GUI-thread timer; goal
//    under 100 ms), the bytes taken, the messages not shown (the queue to the
//    GUI thread is capped; docs/architecture.md, "Limits"), and the resident
//    memory before, at its peak during, and after the flood; and the GUI
//    thread's longest tasks and what it spent its time on, in its own CPU
//    time (gui_task_timer.hpp).
//    Three floods: the waiting robot's traffic as fast as the pty takes it,
//    at 100 times the link rate, and 4 MB/s of garbage (random bytes); and
//    the messages not shown at 10 times the link rate of four mixes (the
//    waiting robot's, an autonomous mission's from the start button to its
//    end (missionTraffic), position messages only, and sensor reports and
//    walls only).
//    Under each flood, once a second, the File > Open shortcut (Ctrl+O) is
//    pressed as a person would, queued behind what the GUI thread has yet
//    to do: its time from the key to the file dialog on screen (goal under
//    100 ms).
// 2. Recording overhead: bytes on disk per byte received, with the link full
//    (11,520 bytes/s of the waiting robot's traffic; goal under 10 %
//    overhead), and at the rate the waiting robot sends.
#include <QApplication>
#include <QDialog>
#include <QEventLoop>
#include <QRandomGenerator>
#include <QTest>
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
#include "tests/support/robot_frames.hpp"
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

// Presses Ctrl+O in the window once a second, as a person would: the key
// waits in the GUI thread's queue behind what is already there, then goes
// the way a real key goes (the shortcut, the menu action, the file dialog).
// Its time from the key to the dialog on screen; the dialog is closed again.
class ShortcutProbe : public QObject {
public:
    explicit ShortcutProbe(QWidget &window) : window_(window)
    {
        qApp->installEventFilter(this);
        QObject::connect(&every_, &QTimer::timeout, this, [this] { press(); });
        every_.start(1000);
    }
    ~ShortcutProbe() override { qApp->removeEventFilter(this); }
    ShortcutProbe(const ShortcutProbe &) = delete;
    ShortcutProbe &operator=(const ShortcutProbe &) = delete;

    // "N presses, M dialogs: min X ms, median Y ms, max Z ms"
    QString summary()
    {
        std::sort(latenciesMs_.begin(), latenciesMs_.end());
        if (latenciesMs_.empty()) {
            return QStringLiteral("%1 presses, no dialog appeared").arg(presses_);
        }
        return QStringLiteral("%1 presses, %2 dialogs (%3 presses lost, no window active): min %4 ms, median %5 ms, "
                              "max %6 ms")
            .arg(presses_)
            .arg(latenciesMs_.size())
            .arg(lost_)
            .arg(latenciesMs_.front(), 0, 'f', 1)
            .arg(latenciesMs_[latenciesMs_.size() / 2], 0, 'f', 1)
            .arg(latenciesMs_.back(), 0, 'f', 1);
    }

protected:
    bool eventFilter(QObject *watched, QEvent *event) override
    {
        if (event->type() == QEvent::Show && qobject_cast<QDialog *>(watched)) {
            if (pressedNs_ != 0) {
                latenciesMs_.push_back(static_cast<double>(ronny::link::monotonicNs() - pressedNs_) / 1e6);
            }
            pressedNs_ = 0;
        }
        return false;
    }

private:
    void press()
    {
        // Every dialog the last press opened closes again (this timer runs in
        // the dialog's own event loop too).
        for (QWidget *widget : QApplication::topLevelWidgets()) {
            if (auto *dialog = qobject_cast<QDialog *>(widget); dialog && dialog->isVisible()) {
                dialog->reject();
                return;
            }
        }
        if (pressedNs_ != 0 && ronny::link::monotonicNs() - pressedNs_ < kLostAfterNs) {
            return; // the last press is still on its way
        }
        if (pressedNs_ != 0) {
            ++lost_; // the key reached no window that had the keyboard
        }
        // The window has the keyboard, as after a person's click (a closed
        // dialog leaves no window active offscreen); the activation is
        // queued ahead of the key.
        window_.activateWindow();
        pressedNs_ = ronny::link::monotonicNs();
        ++presses_;
        QMetaObject::invokeMethod(
            &window_, [this] { QTest::keyClick(&window_, Qt::Key_O, Qt::ControlModifier); }, Qt::QueuedConnection);
    }

    static constexpr int64_t kLostAfterNs = 3'000'000'000;

    QWidget &window_;
    QTimer every_;
    int64_t pressedNs_ = 0;
    int presses_ = 0;
    int lost_ = 0;
    std::vector<double> latenciesMs_;
};

// `bytes` of random bytes: a line with the wrong baud rate, or noise.
QByteArray garbage(int bytes)
{
    QByteArray noise(bytes, Qt::Uninitialized);
    QRandomGenerator generator(29);
    for (char &byte : noise) {
        byte = static_cast<char>(generator.generate() & 0xff);
    }
    return noise;
}

// Position messages only, over the whole map, and the IR sensors relayed,
// odometry and walls only: the mixes that load one model each.
QByteArray positionsOnly()
{
    QByteArray traffic;
    for (int i = 0; i < 33 * 33; ++i) {
        traffic += positionFrame(i % 33, (i / 33 + i) % 33);
    }
    return traffic;
}

QByteArray sensorsAndWalls()
{
    QByteArray traffic;
    for (int i = 0; i < 1000; ++i) {
        uint16_t mm[RONNY_IR_COUNT];
        for (int ray = 0; ray < RONNY_IR_COUNT; ++ray) {
            mm[ray] = static_cast<uint16_t>(100 + (i * 7 + ray * 50) % 700);
        }
        traffic += relayFrame(mm) + odometryFrame(i % 400, i % 90) + wallFrame(i % 33, (i * 3) % 33);
    }
    return traffic;
}

// Messages shown and not shown at 10 times the link rate of one mix.
void unshownAtTenTimes(const char *mix, const QByteArray &traffic, int seconds)
{
    Station station;
    {
        PacedFeeder feeder(station.robot, traffic, 10 * kLinkBytesPerSecond);
        runFor(seconds * 1000, [] {});
        feeder.stop();
    }
    runFor(2000, [] {});
    std::printf("10x the link rate, %s: %lld messages, %lld not shown   (goal: none)\n", mix,
                static_cast<long long>(station.totals().messages),
                static_cast<long long>(station.totals().droppedEvents));
    std::fflush(stdout);
}

void flood(const char *what, const QByteArray &traffic, double bytesPerSecond, int seconds, GuiTaskTimer &tasks)
{
    std::printf("\n== flood: %s ==\n", what);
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
        PacedFeeder feeder(station.robot, traffic, bytesPerSecond);
        ShortcutProbe shortcut(station.window);
        runFor(seconds * 1000, [&] { peak = std::max(peak, residentMiB()); });
        feeder.stop();
        std::printf("Ctrl+O to the file dialog under the flood: %s   (goal: < 100 ms)\n",
                    qPrintable(shortcut.summary()));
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
    const QByteArray traffic = waitingRobotTraffic(QStringLiteral(RONNY_BENCH_MAZE), missionSeconds);
    std::printf("traffic: %lld bytes of %.0f s of the simulated robot waiting at its start (%.0f bytes/s)\n",
                static_cast<long long>(traffic.size()), missionSeconds, traffic.size() / missionSeconds);
    flood("the waiting robot's traffic as fast as the pty takes it", traffic, 0, seconds, app);
    flood("the waiting robot's traffic at 100x the link rate", traffic, 100 * kLinkBytesPerSecond, seconds, app);
    flood("4 MB/s of garbage", garbage(1 << 20), 4e6, seconds, app);
    std::printf("\n");
    unshownAtTenTimes("the waiting robot's mix", traffic, seconds);
    unshownAtTenTimes("an autonomous mission's mix", missionTraffic(QStringLiteral(RONNY_BENCH_MAZE), missionSeconds),
                      seconds);
    unshownAtTenTimes("position messages only", positionsOnly(), seconds);
    unshownAtTenTimes("IR, odometry and walls only", sensorsAndWalls(), seconds);
    std::printf("\n");
    recordingOverhead("at the link rate", traffic, kLinkBytesPerSecond, seconds, "< 10 %");
    recordingOverhead("at the waiting robot's own rate", traffic, traffic.size() / missionSeconds, seconds, "-");
    return 0;
}
