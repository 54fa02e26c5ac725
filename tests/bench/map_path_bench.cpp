// The map's path under sessions of any length (issue 29, item 2). Prints
// figures; asserts nothing (they depend on the machine).
//
//   map_path_bench [--quick | --stream]
//
// 1. Positions: 10 k, 1 M and 10 M positions (a walk through a 15 x 15
//    maze, one square a message) into the map model: the cost of one,
//    the path's points (its budget, docs/architecture.md "Limits") and the
//    memory; then the map view's repaint: a full redraw (the window slid,
//    the map was resized or restyled: every kept point drawn) and the repaint
//    of a new position (what a live session costs), each the median of 30.
//    --quick: 10 k and 100 k.
// 2. A position-heavy stream at ten times the link rate (3-byte positions
//    at 115,200 bytes a second) into the whole window over a pty for 10 s
//    (--quick: 3 s): the messages shown and not shown. --stream: only this.
#include <QApplication>
#include <QElapsedTimer>
#include <QEventLoop>
#include <QImage>
#include <QTemporaryDir>
#include <QTimer>
#include <algorithm>
#include <cstdio>
#include <random>
#include <vector>

#include "tests/support/event_loop.hpp"
#include "model/map_model.hpp"
#include "station/main_window.hpp"
#include "tests/bench/station_load.hpp"
#include "tests/support/temporary_settings.hpp"
#include "widgets/map_view.hpp"

using namespace ronny::test;

namespace {

// A walk through the squares of a 15 x 15 maze north of the start square:
// each step to a neighbour, as the control unit reports them.
class MazeWalk {
public:
    QPoint next()
    {
        static const QPoint kSteps[] = {QPoint(1, 0), QPoint(-1, 0), QPoint(0, 1), QPoint(0, -1)};
        for (;;) {
            const QPoint to = at_ + kSteps[random_() % 4];
            if (to.x() >= 2 && to.x() <= 16 && to.y() >= 9 && to.y() <= 23) {
                at_ = to;
                return at_;
            }
        }
    }

private:
    std::mt19937 random_{7};
    QPoint at_{16, 16};
};

ronny::Message positionAt(QPoint square)
{
    ronny::Msg<RONNY_MSG_POSITION> position;
    position.x = square.x();
    position.y = square.y();
    return position;
}

double medianMs(std::vector<double> values)
{
    std::sort(values.begin(), values.end());
    return values.empty() ? 0.0 : values[values.size() / 2];
}

void positions(long count)
{
    ronny::model::MapModel map;
    MazeWalk walk;
    const double before = residentMiB();
    QElapsedTimer clock;
    clock.start();
    for (long i = 0; i < count; ++i) {
        map.apply(positionAt(walk.next()), i * 0.3);
    }
    const double applyNs = static_cast<double>(clock.nsecsElapsed()) / count;
    const double grown = residentMiB() - before;

    ronny::widgets::MapView view(map);
    view.resize(680, 680);
    QImage image(view.size(), QImage::Format_ARGB32_Premultiplied);
    std::vector<double> full, incremental;
    for (int i = 0; i < 30; ++i) {
        // A width one pixel different each time: the path layer redraws all.
        view.resize(680 + (i % 2), 680);
        clock.restart();
        view.render(&image);
        full.push_back(clock.nsecsElapsed() / 1e6);
        map.apply(positionAt(walk.next()), (count + i) * 0.3);
        clock.restart();
        view.render(&image);
        incremental.push_back(clock.nsecsElapsed() / 1e6);
    }
    std::printf("%10ld positions: %6.0f ns each; path %zu points in %zu runs (budget %zu), %llu kept in all; "
                "memory +%.1f MiB; repaint: full redraw %.2f ms, a new position %.2f ms (median of 30; %zu points "
                "drawn last)\n",
                count, applyNs, map.path().points().size(), map.path().runCount(), ronny::pose::PoseTrack::kBudget,
                static_cast<unsigned long long>(map.path().kept()), grown, medianMs(full), medianMs(incremental),
                view.pathLayer().lastDrawnPoints());
    std::fflush(stdout);
}

void positionStream(int seconds)
{
    QTemporaryDir sessions;
    PtyPair robot;
    TemporarySettings settings;
    ronny::station::MainWindow window(settings.settings());
    window.resize(1200, 820);
    window.show();
    window.session().setRecordingDirectory(sessions.path());
    window.session().openSerial(robot.slavePath(), 115200);
    waitUntil([&] { return window.session().link()->state() == ronny::link::LinkState::Open; });
    // Two neighbouring squares in turn: every message moves the robot.
    QByteArray traffic;
    MazeWalk walk;
    for (int i = 0; i < 4096; ++i) {
        const QPoint square = walk.next();
        traffic.append(static_cast<char>(RONNY_HDR_POSITION));
        traffic.append(static_cast<char>(square.x()));
        traffic.append(static_cast<char>(square.y()));
    }
    const double rate = 10 * kLinkBytesPerSecond;
    int64_t written = 0;
    {
        PacedFeeder feeder(robot, traffic, rate);
        QEventLoop loop;
        QTimer::singleShot(seconds * 1000, &loop, &QEventLoop::quit);
        loop.exec();
        feeder.stop();
        written = feeder.bytesWritten();
    }
    spin(2000); // what was taken is shown (or counted as not shown) first
    const auto &totals = window.session().models().stats().totals();
    std::printf("positions at ten times the link rate (%.0f bytes/s) for %d s into the window: %lld bytes written, "
                "%lld messages, %lld not shown, %lld suspect; path %zu points   (goal: none not shown)\n",
                rate, seconds, static_cast<long long>(written), static_cast<long long>(totals.messages),
                static_cast<long long>(totals.droppedEvents), static_cast<long long>(totals.suspect),
                window.session().models().map().path().points().size());
    std::fflush(stdout);
}

} // namespace

int main(int argc, char **argv)
{
    QApplication app(argc, argv);
    const QLatin1String option(argc == 2 ? argv[1] : "");
    const bool quick = option == QLatin1String("--quick");
    const bool streamOnly = option == QLatin1String("--stream");
    if (argc > 2 || (argc == 2 && !quick && !streamOnly)) {
        std::fprintf(stderr, "usage: map_path_bench [--quick | --stream]\n");
        return 2;
    }
    if (!streamOnly) {
        for (long count : quick ? std::vector<long>{10000, 100000} : std::vector<long>{10000, 1000000, 10000000}) {
            positions(count);
        }
    }
    positionStream(quick ? 3 : 10);
    return 0;
}
