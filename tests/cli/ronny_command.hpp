// The `ronny` binary under test: RONNY_CLI_PATH is a definition of the test
// executable that runs it (tests/cli/CMakeLists.txt).
#ifndef RONNY_TESTS_CLI_RONNY_COMMAND_HPP
#define RONNY_TESTS_CLI_RONNY_COMMAND_HPP

#include <string>

namespace ronny::test {

inline const std::string kRonny = RONNY_CLI_PATH;

// Whether a command's output holds `part` (one helper for every test file:
// the unity builds join them).
inline bool contains(const std::string &text, const std::string &part) { return text.find(part) != std::string::npos; }

} // namespace ronny::test

#endif
