// The `ronny` commands' standard output, checked: a full disk, a closed pipe
// or /dev/full must end the command with a message and a non-zero status,
// never a silent success.
#ifndef RONNY_CLI_OUTPUT_HPP
#define RONNY_CLI_OUTPUT_HPP

#include <cstddef>
#include <string>

namespace ronny::cli {

// Writes to stdout, remembering the first failure's reason. Once a write
// failed, later writes are skipped.
void writeOut(const char *data, std::size_t length);
inline void writeOut(const std::string &text) { writeOut(text.data(), text.size()); }
// printf-style.
void writeOutf(const char *format, ...) __attribute__((format(printf, 1, 2)));

// Hands what was written so far to the system (a reader of a pipe sees it).
void flushOut();

// Whether a write has failed (a full disk, a closed pipe): a command stops
// reading its input then, since nothing more can reach its output.
bool outputFailed();

// Flushes stdout. When anything could not be written, prints "ronny
// COMMAND: cannot write the output: REASON" ("ronny: ..." for a null
// command) and returns false.
bool finishOutput(const char *command);

} // namespace ronny::cli

#endif
