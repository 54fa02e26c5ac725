// The load the station's endurance benches put on it: the robot's own
// traffic (what the simulated robot sends during an autonomous mission),
// written into a pseudo-terminal at a steady byte rate by a thread of its
// own, and the process's resident memory and CPU time.
#ifndef RONNY_TESTS_BENCH_STATION_LOAD_HPP
#define RONNY_TESTS_BENCH_STATION_LOAD_HPP

#include <QByteArray>
#include <QString>
#include <atomic>
#include <cstdint>
#include <thread>

#include "tests/support/pty_pair.hpp"

namespace ronny::test {

// The robot's link: 115200 baud, 10 bits a byte (2015 system section 11.3).
constexpr double kLinkBytesPerSecond = 11520.0;

// What the simulated robot sends the PC in the maze file `mazePath` (both
// throw std::runtime_error when the maze cannot be used):
// waitingRobotTraffic: `seconds` of the robot switched on and waiting at its
// start, never pressed (15,360 bytes in 240 s: the load every soak and
// flood figure before session 6 was measured with);
// missionTraffic: the first `seconds` of an autonomous mission, the start
// pressed as every mission run presses it (sim::runMission), all of it when
// the mission ends sooner.
QByteArray waitingRobotTraffic(const QString &mazePath, double seconds);
QByteArray missionTraffic(const QString &mazePath, double seconds);

// Writes `traffic` over and over into the pty's robot side at
// `bytesPerSecond` (in 10 ms slices) until stopped, and reads what the
// station sends back so its side never fills up. bytesPerSecond <= 0: as
// fast as the pty takes it.
class PacedFeeder {
public:
    PacedFeeder(PtyPair &pty, QByteArray traffic, double bytesPerSecond);
    ~PacedFeeder();
    PacedFeeder(const PacedFeeder &) = delete;
    PacedFeeder &operator=(const PacedFeeder &) = delete;

    void stop();
    int64_t bytesWritten() const { return written_.load(); }
    // The feeder thread's own CPU time, to leave out of the station's.
    double cpuSeconds() const { return cpuMicroseconds_.load() / 1e6; }

private:
    void run();

    PtyPair &pty_;
    const QByteArray traffic_;
    const double bytesPerSecond_;
    std::atomic<bool> stopping_{false};
    std::atomic<int64_t> written_{0};
    std::atomic<int64_t> cpuMicroseconds_{0};
    std::thread thread_;
};

// The process's resident set (VmRSS), in MiB.
double residentMiB();
// User + system CPU time of the whole process, in seconds.
double processCpuSeconds();
// Total size of the files in a folder and its subfolders, in bytes.
int64_t folderBytes(const QString &path);

} // namespace ronny::test

#endif
