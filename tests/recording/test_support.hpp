// Helpers of the recording tests: scratch files and running programs.
#ifndef RONNY_TESTS_RECORDING_TEST_SUPPORT_HPP
#define RONNY_TESTS_RECORDING_TEST_SUPPORT_HPP

#include <cstdint>
#include <string>
#include <sys/types.h>
#include <vector>

#include "recording/session_header.hpp"
#include "sample_session.hpp"

namespace ronny::recording::testing {

// Writes chunks with the recording writer; returns the file's bytes.
std::vector<uint8_t> writeRecording(const std::string &path, const SessionHeader &header,
                                    const std::vector<sample::Chunk> &chunks);

// A few chunks of both directions, with known times.
std::vector<sample::Chunk> smallSession();

// A new empty directory for one test, under the build tree.
std::string scratchDirectory(const std::string &testName);

std::vector<uint8_t> readBytes(const std::string &path);
void writeBytes(const std::string &path, const std::vector<uint8_t> &bytes);

struct ProcessResult {
    int exitStatus = -1; // the exit code, or -1 when the program did not exit normally
    std::string out;
    std::string err;
};

// Runs a program to its end and collects its output.
ProcessResult runProgram(const std::vector<std::string> &argv);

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

} // namespace ronny::recording::testing

#endif
