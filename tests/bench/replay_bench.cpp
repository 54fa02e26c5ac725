#include "tests/bench/replay_bench.hpp"

#include <QCoreApplication>
#include <QElapsedTimer>
#include <QTemporaryDir>
#include <algorithm>
#include <cstdio>
#include <random>
#include <vector>

#include "link/replay_link.hpp"
#include "station/main_window.hpp"
#include "tests/support/event_loop.hpp"
#include "tests/support/long_session.hpp"
#include "tests/support/robot_frames.hpp"
#include "tests/support/scanned_replay.hpp"
#include "tests/support/temporary_settings.hpp"

using namespace ronny::link;
using namespace ronny::model;
using namespace ronny::widgets;

namespace ronny::test {

void benchReplaySeek(int seeks)
{
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("long.ronnyrec"));
    const int records = writeLongSession(path, 30);
    TemporarySettings settings;
    station::MainWindow window(settings.settings());
    window.resize(1100, 800);
    window.show();

    QElapsedTimer clock;
    clock.start();
    if (!openScannedReplay(window.session(), path)) {
        std::printf("replay: cannot open the 30-minute session\n");
        return;
    }
    const double loadMs = static_cast<double>(clock.nsecsElapsed()) / 1e6;
    ReplayLink *replay = window.session().replay();
    std::mt19937 random(6);
    std::uniform_int_distribution<uint64_t> anywhere(0, replay->durationUs());
    std::vector<double> times;
    for (int i = 0; i < seeks; ++i) {
        const uint64_t target = i % 2 ? anywhere(random) : 0; // every other seek rewinds
        clock.restart();
        replay->seek(target);
        replay->finishSeek();
        QCoreApplication::processEvents(); // the repaint the seek asked for
        times.push_back(static_cast<double>(clock.nsecsElapsed()) / 1e6);
    }
    std::sort(times.begin(), times.end());
    std::printf("replay: 30-minute session, %d records, %zu events: load %.1f ms; seek (models rebuilt, "
                "repainted) p50 %.2f ms  max %.2f ms   (goal: feels instant, < 100 ms)\n",
                records, replay->timeline().eventCount(), loadMs, times[times.size() / 2], times.back());
}

} // namespace ronny::test
