// What the station's mission tracker (app/mission's MissionTracker) keeps
// as missions go by: the traffic of `soak_bench --traffic mission` (the
// simulated robot's autonomous mission in the benches' maze, start to end,
// repeated, timed as if it came at ten times the link's byte rate: a new
// mission every 0.43 s) decoded and applied mission after mission, without
// the window. After every tenth mission it prints the
// missions kept, the timeline's events and the heap in use (glibc's
// mallinfo2: the bytes handed out, not the pages the allocator holds), so
// the growth per mission and the point where the budgets are full
// (kMaxMissions, the timeline's kMaxEvents) show apart from the rest of the
// station (the soak, docs/performance.md).
//
//   mission_tracker_bench [--missions N]   (default 150)
#include <QCoreApplication>
#include <QString>
#include <cstdio>
#include <cstdlib>
#include <malloc.h>
#include <vector>

#include "mission/mission_tracker.hpp"
#include "recording/timed_decoder.hpp"
#include "tests/bench/station_load.hpp"

using namespace ronny;

namespace {

// Bytes the allocator has handed out and not been given back.
double heapInUseMiB() { return static_cast<double>(mallinfo2().uordblks) / (1 << 20); }

int missionCount(int argc, char **argv)
{
    if (argc == 3 && QString::fromLocal8Bit(argv[1]) == QLatin1String("--missions")) {
        bool ok = false;
        const int missions = QString::fromLocal8Bit(argv[2]).toInt(&ok);
        if (ok && missions > 0) {
            return missions;
        }
    }
    if (argc != 1) {
        std::fprintf(stderr, "usage: mission_tracker_bench [--missions N]\n");
        return -1;
    }
    return 150;
}

} // namespace

int main(int argc, char **argv)
{
    QCoreApplication app(argc, argv);
    const int missions = missionCount(argc, argv);
    if (missions < 0) {
        return 2;
    }
    const QByteArray traffic = test::missionTraffic(QStringLiteral(RONNY_BENCH_MAZE), 240);
    // The soak's pace: 10 ms slices of ten times the link's bytes a second.
    const double bytesPerSecond = 10 * test::kLinkBytesPerSecond;
    const qsizetype slice = static_cast<qsizetype>(bytesPerSecond / 100);
    std::printf("traffic: %lld bytes of a mission, timed at %.0f bytes/s, %d times\n",
                static_cast<long long>(traffic.size()), bytesPerSecond, missions);

    recording::TimedDecoder decoder;
    mission::MissionTracker tracker;
    std::vector<recording::TimedEvent> events;
    uint64_t sentBytes = 0, messages = 0;
    const double heapAtStart = heapInUseMiB();
    std::printf("%8s %8s %8s %10s %12s\n", "mission", "kept", "time s", "timeline", "heap MiB");
    for (int mission = 1; mission <= missions; ++mission) {
        for (qsizetype at = 0; at < traffic.size(); at += slice) {
            recording::Record record;
            record.timeUs = static_cast<uint64_t>(static_cast<double>(sentBytes) * 1e6 / bytesPerSecond);
            const QByteArray piece = traffic.mid(at, slice);
            record.bytes.assign(piece.begin(), piece.end());
            sentBytes += static_cast<uint64_t>(piece.size());
            events.clear();
            decoder.feed(record, events);
            tracker.apply(events);
            messages += events.size();
        }
        if (mission % 10 == 0 || mission == missions) {
            std::printf("%8d %8zu %8.0f %10zu %12.2f\n", mission, tracker.missions().size(),
                        static_cast<double>(sentBytes) / bytesPerSecond, tracker.timeline().events().size(),
                        heapInUseMiB() - heapAtStart);
            std::fflush(stdout);
        }
    }
    std::printf("messages applied: %llu\n", static_cast<unsigned long long>(messages));
    return 0;
}
