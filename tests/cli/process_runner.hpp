// Runs a program with its standard input taken from a file and captures its
// standard output, standard error and exit status (for the CLI tests, which
// run the real `ronny` binary).
#ifndef RONNY_TESTS_PROCESS_RUNNER_HPP
#define RONNY_TESTS_PROCESS_RUNNER_HPP

#include <chrono>
#include <string>
#include <vector>

#include <sys/types.h>

namespace ronny_test {

struct ProcessResult {
    int exitStatus = -1; // -1 when the program did not exit normally
    std::string out;
    std::string err;
};

// Runs argv[0] with the arguments argv[1..]; stdin comes from stdinPath
// ("/dev/null" for none). workDir holds the capture files.
ProcessResult runProcess(const std::vector<std::string> &argv, const std::string &stdinPath,
                         const std::string &workDir);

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
    // The first line on its stdout, waiting at most `limit` (empty if none).
    std::string firstLine(std::chrono::milliseconds limit);
    // SIGTERM, then the exit status (-1 when it did not exit normally).
    int stop();

private:
    pid_t pid_ = -1;
    int stdout_ = -1;
    int status_ = -1;
};

std::string readFile(const std::string &path);
void writeFile(const std::string &path, const std::string &contents);

} // namespace ronny_test

#endif
