// Opening and seeking in a big replay: a recording of the full link rate
// (tests/support/long_session.hpp) of about --mb megabytes (150 by default;
// the station caps a session file at 256 MB), written to a temporary folder
// (--dir, else the system's). Prints, as medians of --runs openings: how long
// opening blocks the GUI thread, how long until the length and marks are
// known, and a backward seek to the middle (the models rebuilt) after the
// replay reached the end: the longest time the GUI thread went without
// handling events during it (the seek works in slices), and how long until
// the models showed the middle. Figures only.
//   replay_open_bench [--mb N] [--runs N] [--dir DIR]
#include <QCoreApplication>
#include <QElapsedTimer>
#include <QEventLoop>
#include <QFileInfo>
#include <QTemporaryDir>
#include <QTimer>
#include <algorithm>
#include <cstdio>
#include <vector>

#include "link/replay_link.hpp"
#include "session/session.hpp"
#include "tests/support/long_session.hpp"

using namespace ronny::link;
using namespace ronny::session;

namespace {

double msSince(const QElapsedTimer &clock) { return static_cast<double>(clock.nsecsElapsed()) / 1e6; }

double median(std::vector<double> values)
{
    std::sort(values.begin(), values.end());
    return values.empty() ? 0.0 : values[values.size() / 2];
}

QString argument(const QStringList &arguments, const QString &name, const QString &fallback)
{
    const qsizetype at = arguments.indexOf(name);
    return at >= 0 && at + 1 < arguments.size() ? arguments[at + 1] : fallback;
}

} // namespace

int main(int argc, char **argv)
{
    QCoreApplication app(argc, argv);
    const QStringList arguments = app.arguments();
    const qint64 megabytes = argument(arguments, QStringLiteral("--mb"), QStringLiteral("150")).toLongLong();
    const int runs = argument(arguments, QStringLiteral("--runs"), QStringLiteral("3")).toInt();
    QTemporaryDir dir(argument(arguments, QStringLiteral("--dir"), QDir::tempPath()) + QStringLiteral("/replay-bench-XXXXXX"));
    const QString path = dir.filePath(QStringLiteral("full-link.ronnyrec"));
    QElapsedTimer clock;
    clock.start();
    ronny::test::writeFullLinkSession(path, megabytes * 1000 * 1000);
    std::printf("replay_open_bench: wrote %.1f MB in %.0f ms\n", static_cast<double>(QFileInfo(path).size()) / 1e6,
                msSince(clock));

    std::vector<double> blocked, known, seekBlocked, seekDone;
    Session session;
    for (int run = 0; run < runs; ++run) {
        clock.restart();
        if (!session.openReplay(path)) {
            std::printf("replay_open_bench: cannot open the recording\n");
            return 1;
        }
        blocked.push_back(msSince(clock));
        ReplayLink *replay = session.replay();
        if (!replay->isScanned()) {
            QEventLoop idle; // as the window's loop waits: asleep until something happens
            QObject::connect(replay, &ReplayLink::scanned, &idle, &QEventLoop::quit);
            idle.exec();
        }
        known.push_back(msSince(clock));
        replay->seek(replay->durationUs());
        replay->finishSeek();
        // The backward seek as the window sees it: the event loop runs
        // between the seek's slices; the longest stretch without it is
        // the longest the window could not answer.
        double longestBlockMs = 0;
        QElapsedTimer sinceLoop;
        QTimer loopProbe;
        loopProbe.setInterval(0);
        QObject::connect(&loopProbe, &QTimer::timeout, [&] {
            longestBlockMs = std::max(longestBlockMs, msSince(sinceLoop));
            sinceLoop.restart();
        });
        QEventLoop seeking;
        QObject::connect(replay, &ReplayLink::seekFinished, &seeking, &QEventLoop::quit);
        clock.restart();
        sinceLoop.start();
        replay->seek(replay->durationUs() / 2);
        longestBlockMs = msSince(sinceLoop); // the part inside seek()
        if (replay->isSeeking()) {
            sinceLoop.restart();
            loopProbe.start();
            seeking.exec();
            loopProbe.stop();
        }
        seekDone.push_back(msSince(clock));
        seekBlocked.push_back(longestBlockMs);
        std::printf("  run %d: open blocks %.1f ms, length known after %.1f ms, %zu events; "
                    "backward seek end -> middle: done after %.1f ms, GUI thread blocked %.1f ms at most\n",
                    run + 1, blocked.back(), known.back(), replay->timeline().eventCount(), seekDone.back(),
                    seekBlocked.back());
        session.close();
    }
    std::printf("replay_open_bench: medians of %d: open blocks the GUI thread %.1f ms; length and marks known after "
                "%.1f ms; backward seek to the middle done after %.1f ms, blocking the GUI thread %.1f ms at most\n",
                runs, median(blocked), median(known), median(seekDone), median(seekBlocked));
    return 0;
}
