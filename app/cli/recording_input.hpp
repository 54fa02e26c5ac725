// Reading a recording named on the command line (a path or "-" for stdin)
// for the recording commands, with their damage reports on stderr.
#ifndef RONNY_CLI_RECORDING_INPUT_HPP
#define RONNY_CLI_RECORDING_INPUT_HPP

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <optional>
#include <string>

#include "cli/input.hpp"
#include "recording/reader.hpp"

namespace ronny::cli {

// Reads the rest of a stream as a recording whose first `length` bytes were
// already read into `start`. readFailed tells whether a read error ended it.
recording::Recording readRecordingStream(std::FILE *file, const uint8_t *start, std::size_t length,
                                         bool &readFailed);

// Prints every damage report as "ronny COMMAND: NAME: damaged at byte ...".
// Returns false (after saying so) when nothing could be read.
bool reportDamage(const char *command, const std::string &name,
                  const recording::Recording &recording, bool readFailed);

// Opens and reads a recording for a command; prints what is wrong and
// returns nothing when nothing could be read.
std::optional<recording::Recording> loadRecording(const char *command, const std::string &path);

} // namespace ronny::cli

#endif
