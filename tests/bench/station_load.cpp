#include "tests/bench/station_load.hpp"

#include <QDirIterator>
#include <QFileInfo>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <stdexcept>
#include <sys/resource.h>
#include <vector>

#include "sim/maze_load.hpp"
#include "sim/mission_run.hpp"
#include "sim/simulation.hpp"

namespace ronny::test {

namespace {
sim::Maze benchMaze(const QString &mazePath)
{
    std::vector<std::string> problems;
    const std::optional<sim::Maze> maze = sim::loadValidMaze(mazePath.toStdString(), problems);
    if (!maze) {
        throw std::runtime_error("cannot use the maze " + mazePath.toStdString());
    }
    return *maze;
}
} // namespace

QByteArray waitingRobotTraffic(const QString &mazePath, double seconds)
{
    sim::Simulation simulation(benchMaze(mazePath));
    QByteArray traffic;
    while (sim::seconds(simulation.now()) < seconds) {
        simulation.step(10 * sim::kMillisecond);
        const std::vector<uint8_t> bytes = simulation.pcRead();
        traffic.append(reinterpret_cast<const char *>(bytes.data()), static_cast<qsizetype>(bytes.size()));
    }
    return traffic;
}

QByteArray missionTraffic(const QString &mazePath, double seconds)
{
    const sim::MissionRun run = sim::runMission(benchMaze(mazePath), sim::SimulationOptions{});
    QByteArray traffic;
    for (const sim::TimedChunk &chunk : run.chunks) {
        if (sim::seconds(chunk.at) >= seconds) {
            break;
        }
        traffic.append(reinterpret_cast<const char *>(chunk.bytes.data()), static_cast<qsizetype>(chunk.bytes.size()));
    }
    return traffic;
}

PacedFeeder::PacedFeeder(PtyPair &pty, QByteArray traffic, double bytesPerSecond)
    : pty_(pty), traffic_(std::move(traffic)), bytesPerSecond_(bytesPerSecond)
{
    if (traffic_.isEmpty()) {
        throw std::runtime_error("no traffic to feed");
    }
    thread_ = std::thread([this] { run(); });
}

PacedFeeder::~PacedFeeder() { stop(); }

void PacedFeeder::stop()
{
    stopping_ = true;
    if (thread_.joinable()) {
        thread_.join();
    }
}

namespace {
int64_t threadCpuMicroseconds()
{
    rusage usage{};
    getrusage(RUSAGE_THREAD, &usage);
    return (usage.ru_utime.tv_sec + usage.ru_stime.tv_sec) * 1000000ll + usage.ru_utime.tv_usec +
           usage.ru_stime.tv_usec;
}
} // namespace

void PacedFeeder::run()
{
    using Clock = std::chrono::steady_clock;
    const auto start = Clock::now();
    const qsizetype unpacedSlice = 4096;
    qsizetype offset = 0;
    while (!stopping_) {
        qsizetype slice = unpacedSlice;
        if (bytesPerSecond_ > 0) {
            // The bytes due by now, so a late slice catches up.
            const double elapsed = std::chrono::duration<double>(Clock::now() - start).count();
            slice = static_cast<qsizetype>(elapsed * bytesPerSecond_) - static_cast<qsizetype>(written_.load());
        }
        while (slice > 0) {
            const qsizetype piece = std::min(slice, traffic_.size() - offset);
            pty_.write(traffic_.mid(offset, piece));
            offset = (offset + piece) % traffic_.size();
            written_ += piece;
            slice -= piece;
        }
        pty_.readAvailable();
        cpuMicroseconds_ = threadCpuMicroseconds();
        if (bytesPerSecond_ > 0) {
            std::this_thread::sleep_for(std::chrono::milliseconds(10));
        }
    }
}

double residentMiB()
{
    std::FILE *status = std::fopen("/proc/self/status", "r");
    if (!status) {
        return 0;
    }
    char line[256];
    long kib = 0;
    while (std::fgets(line, sizeof line, status)) {
        if (std::strncmp(line, "VmRSS:", 6) == 0) {
            kib = std::strtol(line + 6, nullptr, 10);
            break;
        }
    }
    std::fclose(status);
    return static_cast<double>(kib) / 1024.0;
}

double processCpuSeconds()
{
    rusage usage{};
    getrusage(RUSAGE_SELF, &usage);
    return static_cast<double>(usage.ru_utime.tv_sec + usage.ru_stime.tv_sec) +
           static_cast<double>(usage.ru_utime.tv_usec + usage.ru_stime.tv_usec) / 1e6;
}

int64_t folderBytes(const QString &path)
{
    int64_t total = 0;
    QDirIterator files(path, QDir::Files, QDirIterator::Subdirectories);
    while (files.hasNext()) {
        total += QFileInfo(files.next()).size();
    }
    return total;
}

} // namespace ronny::test
