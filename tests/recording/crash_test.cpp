// Crash safety: a child process records and is killed with SIGKILL in the
// middle of the session. Every record it reported as written before the kill
// must be in the file, intact and in order.
#include <gtest/gtest.h>

#include <chrono>
#include <csignal>
#include <cstdio>
#include <thread>

#include <fcntl.h>
#include <poll.h>
#include <sys/wait.h>
#include <unistd.h>

#include "recording/reader.hpp"
#include "recording/writer.hpp"
#include "tests/support/recording_files.hpp"

namespace ronny::recording {
namespace {

constexpr uint32_t kChildRecordLimit = 2000000; // the child stops here if never killed

// The bytes of record number i: its number and a length that varies.
std::vector<uint8_t> recordBytes(uint32_t i)
{
    std::vector<uint8_t> bytes(4 + i % 37);
    for (std::size_t k = 0; k < bytes.size(); ++k)
        bytes[k] = static_cast<uint8_t>(k < 4 ? i >> (8 * k) : i + k);
    return bytes;
}

// The child: records as fast as it can and reports each record's number on
// the pipe once append() has returned.
[[noreturn]] void recordUntilKilled(const std::string &path, int reportFd)
{
    try {
        Writer writer(path, SessionHeader{});
        for (uint32_t i = 0; i < kChildRecordLimit; ++i) {
            const auto bytes = recordBytes(i);
            const Direction direction = i % 3 == 0 ? Direction::Sent : Direction::Received;
            if (!writer.appendAt(direction, i, bytes.data(), bytes.size()))
                ::_exit(3);
            if (::write(reportFd, &i, sizeof i) != static_cast<ssize_t>(sizeof i))
                ::_exit(4);
        }
    } catch (...) {
        ::_exit(5);
    }
    ::_exit(0);
}

// Reads reports from the pipe: the highest number seen, -1 for none.
int64_t drainReports(int fd, int64_t highest, bool untilEnd)
{
    uint32_t numbers[1024];
    for (;;) {
        pollfd entry{fd, POLLIN, 0};
        if (::poll(&entry, 1, untilEnd ? 1000 : 0) <= 0)
            return highest;
        const ssize_t got = ::read(fd, numbers, sizeof numbers);
        if (got <= 0)
            return highest;
        // Reports are 4-byte writes to a pipe, so they arrive whole.
        const std::size_t count = static_cast<std::size_t>(got) / sizeof numbers[0];
        if (count > 0)
            highest = numbers[count - 1];
    }
}

struct KillOutcome {
    int64_t lastReported = -1;
    std::size_t recordsInFile = 0;
    std::size_t damageReports = 0;
};

KillOutcome recordAndKill(const std::string &path, std::chrono::milliseconds after)
{
    int report[2];
    if (::pipe(report) != 0)
        throw std::runtime_error("pipe failed");
    const pid_t child = ::fork();
    if (child == 0) {
        ::close(report[0]);
        recordUntilKilled(path, report[1]);
    }
    ::close(report[1]);
    ::fcntl(report[0], F_SETFL, O_NONBLOCK);
    KillOutcome outcome;
    const auto deadline = std::chrono::steady_clock::now() + after;
    while (std::chrono::steady_clock::now() < deadline || outcome.lastReported < 100) {
        outcome.lastReported = drainReports(report[0], outcome.lastReported, false);
        std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
    ::kill(child, SIGKILL);
    int status = 0;
    ::waitpid(child, &status, 0);
    EXPECT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL) << "the child ended by itself";
    // Reports already in the pipe were sent before the kill.
    outcome.lastReported = drainReports(report[0], outcome.lastReported, true);
    ::close(report[0]);

    const Recording read = readRecordingFile(path);
    EXPECT_TRUE(read.readable());
    outcome.recordsInFile = read.records.size();
    outcome.damageReports = read.damage.size();
    for (std::size_t i = 0; i < read.records.size(); ++i) {
        const auto index = static_cast<uint32_t>(i);
        EXPECT_EQ(read.records[i].timeUs, index);
        EXPECT_EQ(read.records[i].bytes, recordBytes(index)) << "record " << i;
        if (read.records[i].timeUs != index)
            break;
    }
    return outcome;
}

TEST(CrashSafety, EveryReportedRecordSurvivesSigkill)
{
    const std::string dir = testing::scratchDirectory("crash");
    for (int round = 0; round < 5; ++round) {
        const std::string path = dir + "/killed-" + std::to_string(round) + ".ronnyrec";
        const KillOutcome outcome = recordAndKill(path, std::chrono::milliseconds(30 + 40 * round));
        ASSERT_GE(outcome.lastReported, 100);
        // Everything reported is there; at most the one record being written
        // when the kill came may be missing or cut short.
        EXPECT_GE(static_cast<int64_t>(outcome.recordsInFile), outcome.lastReported + 1);
        EXPECT_LE(outcome.recordsInFile, static_cast<std::size_t>(outcome.lastReported) + 2);
        EXPECT_LE(outcome.damageReports, 1u);
        std::printf("[ measure  ] round %d: %lld records reported, %zu in the file, %zu damage\n",
                    round, static_cast<long long>(outcome.lastReported + 1), outcome.recordsInFile,
                    outcome.damageReports);
    }
}

} // namespace
} // namespace ronny::recording
