// Runs programs for the tests that run the real binaries (`ronny`,
// `ronny-emu`): to their end with their output collected, or in the
// background with their standard output on a pipe.
#ifndef RONNY_TESTS_SUPPORT_PROCESS_RUNNER_HPP
#define RONNY_TESTS_SUPPORT_PROCESS_RUNNER_HPP

#include <chrono>
#include <string>
#include <sys/types.h>
#include <vector>

namespace ronny::test {

struct ProcessResult {
    int exitStatus = -1; // the exit code, or -1 when the program did not exit normally
    std::string out;
    std::string err;
};

// Runs argv[0] with the arguments argv[1..] to its end; stdin comes from
// stdinPath.
ProcessResult runProcess(const std::vector<std::string> &argv, const std::string &stdinPath = "/dev/null");

// A program running in the background with its standard output on a pipe,
// e.g. `ronny sim --pty`, whose first line is the pseudo-terminal's path.
// Stopped (SIGTERM) at the latest when destroyed.
class BackgroundProcess {
public:
    explicit BackgroundProcess(const std::vector<std::string> &argv);
    ~BackgroundProcess();
    BackgroundProcess(const BackgroundProcess &) = delete;
    BackgroundProcess &operator=(const BackgroundProcess &) = delete;

    bool started() const { return pid_ > 0; }
    // The next line on its stdout (without '\n'), waiting at most `limit`;
    // empty at its end or when none came.
    std::string readLine(std::chrono::milliseconds limit);
    // The next `count` bytes on its stdout, waiting at most `limit`; fewer
    // (what came) at its end or when the time is up.
    std::string readBytes(std::size_t count, std::chrono::milliseconds limit);
    // Waits at most `limit` for it to end by itself; its exit status, or -1.
    int wait(std::chrono::milliseconds limit);
    // SIGTERM, then the exit status (-1 when it did not exit normally).
    int stop();

private:
    // Reads what stdout has into buffered_, waiting until `deadline` at most;
    // false at its end or when nothing came in time.
    bool readMore(std::chrono::steady_clock::time_point deadline);

    pid_t pid_ = -1;
    int stdout_ = -1;
    int status_ = -1;
    std::string buffered_;
};

std::string readFile(const std::string &path);
void writeFile(const std::string &path, const std::string &contents);

} // namespace ronny::test

#endif
