// The `ronny` binary under test: RONNY_CLI_PATH is a definition of the test
// executable that runs it (tests/cli/CMakeLists.txt).
#ifndef RONNY_TESTS_CLI_RONNY_COMMAND_HPP
#define RONNY_TESTS_CLI_RONNY_COMMAND_HPP

#include <string>

namespace ronny::test {

inline const std::string kRonny = RONNY_CLI_PATH;

} // namespace ronny::test

#endif
