// Reading a recording named on the command line (a path or "-" for stdin)
// for the recording commands: record by record as the file is read, so memory
// stays the same whatever the file's size, with the damage reports on stderr.
#ifndef RONNY_CLI_RECORDING_INPUT_HPP
#define RONNY_CLI_RECORDING_INPUT_HPP

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "cli/input.hpp"
#include "recording/parser.hpp"
#include "recording/record_stream.hpp"

namespace ronny::cli {

class RecordingStream : public recording::RecordStream {
public:
    // Reads `input` from where it is; its first `length` bytes were already
    // read into `start`. Before waiting for more input, flushes what the
    // command wrote to stdout, so its output follows a live file.
    explicit RecordingStream(Input &input, const uint8_t *start = nullptr, std::size_t length = 0);
};

// Prints every damage report as "ronny COMMAND: NAME: damaged at byte ...".
// Returns false (after saying so) when nothing could be read.
bool reportDamage(const char *command, const std::string &name, const RecordingStream &stream);

// A recording opened for a command, its header read.
struct OpenedRecording {
    std::unique_ptr<Input> input;
    std::unique_ptr<RecordingStream> stream;
};

// Opens a recording for a command; prints what is wrong and returns nothing
// when it cannot be opened or is not a readable recording.
std::optional<OpenedRecording> openRecording(const char *command, const std::string &path);

} // namespace ronny::cli

#endif
