// Runs a program with its standard input taken from a file and captures its
// standard output, standard error and exit status (for the CLI tests, which
// run the real `ronny` binary).
#ifndef RONNY_TESTS_PROCESS_RUNNER_HPP
#define RONNY_TESTS_PROCESS_RUNNER_HPP

#include <string>
#include <vector>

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

std::string readFile(const std::string &path);
void writeFile(const std::string &path, const std::string &contents);

} // namespace ronny_test

#endif
