// `ronny emu --pty` as the station meets it: the port opened the moment its
// path is printed (before the emulated chips have run a millisecond), five
// times over. Each time the emulated robot must start its mission: the
// first mapped square (0x33) comes over the port.
#include <gtest/gtest.h>

#include <chrono>
#include <string>

#include <fcntl.h>
#include <poll.h>
#include <termios.h>
#include <unistd.h>

#include "sim/pc_stream_monitor.hpp"
#include "tests/firmware/emu/emu_test_support.hpp"
#include "tests/support/process_runner.hpp"

namespace ronny::emu::test {
namespace {

// Wall time one run may take to its first mapped square: about 2.5 s of
// emulated time, which the sanitizer build emulates several times slower
// than real time on a busy machine.
constexpr auto kFirstSquareLimit = std::chrono::seconds(90);

struct PtyRun {
    bool opened = false;
    size_t mappedSquares = 0;
    double wallS = 0.0;
};

PtyRun openAtOnceAndWaitForASquare()
{
    ronny::test::BackgroundProcess emu(
        {RONNY_CLI_PROGRAM, "emu", "--maze", bundledMaze("01-straight.txt"), "--pty"});
    const auto begin = std::chrono::steady_clock::now();
    PtyRun run;
    const std::string path = emu.readLine(std::chrono::seconds(30));
    const int fd = path.empty() ? -1 : ::open(path.c_str(), O_RDWR | O_NOCTTY | O_NONBLOCK);
    if (fd < 0)
        return run;
    run.opened = true;
    termios raw{};
    if (::tcgetattr(fd, &raw) == 0) {
        ::cfmakeraw(&raw);
        ::tcsetattr(fd, TCSANOW, &raw);
    }
    sim::PcStreamMonitor stream;
    while (stream.mappedSquares().empty() && std::chrono::steady_clock::now() - begin < kFirstSquareLimit) {
        pollfd entry{fd, POLLIN, 0};
        ::poll(&entry, 1, 50);
        uint8_t buffer[512];
        ssize_t got;
        while ((got = ::read(fd, buffer, sizeof buffer)) > 0)
            stream.feed(buffer, static_cast<size_t>(got), 0);
    }
    run.mappedSquares = stream.mappedSquares().size();
    run.wallS = std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
    ::close(fd);
    emu.stop();
    return run;
}

TEST(PtyStart, OpenedAtOnceFiveTimesTheRobotStartsEachTime)
{
    for (int attempt = 1; attempt <= 5; ++attempt) {
        const PtyRun run = openAtOnceAndWaitForASquare();
        ASSERT_TRUE(run.opened) << "attempt " << attempt;
        EXPECT_GT(run.mappedSquares, 0u) << "attempt " << attempt << ": no mapped square in " << run.wallS << " s";
        std::printf("attempt %d: first mapped square after %.1f s of wall time\n", attempt, run.wallS);
    }
}

} // namespace
} // namespace ronny::emu::test
