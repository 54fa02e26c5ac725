// Runs programs for the CLI tests, which run the real `ronny` binary: to
// their end with their output collected, or left running with their
// standard output on a pipe.
#ifndef RONNY_TESTS_CLI_PROCESS_RUNNER_HPP
#define RONNY_TESTS_CLI_PROCESS_RUNNER_HPP

#include <string>
#include <sys/types.h>
#include <vector>

namespace ronny_test {

struct ProcessResult {
    int exitStatus = -1; // the exit code, or -1 when the program did not exit normally
    std::string out;
    std::string err;
};

// Runs argv[0] with the arguments argv[1..] to its end; stdin comes from
// stdinPath.
ProcessResult runProcess(const std::vector<std::string> &argv, const std::string &stdinPath = "/dev/null");

// A program left running, with its stdout on a pipe.
class RunningProgram {
public:
    explicit RunningProgram(const std::vector<std::string> &argv);
    ~RunningProgram(); // kills the program if still running
    RunningProgram(const RunningProgram &) = delete;
    RunningProgram &operator=(const RunningProgram &) = delete;

    // The next line of its stdout (without '\n'); empty at end or after timeoutMs.
    std::string readLine(int timeoutMs);
    // Waits for it to end (at most timeoutMs); its exit code, or -1.
    int wait(int timeoutMs);

private:
    pid_t pid_ = -1;
    int out_ = -1;
    std::string buffered_;
};

std::string readFile(const std::string &path);
void writeFile(const std::string &path, const std::string &contents);

} // namespace ronny_test

#endif
