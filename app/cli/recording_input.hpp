// Reading a recording named on the command line (a path or "-" for stdin)
// for the recording commands: record by record as the file is read, so memory
// stays the same whatever the file's size, with the damage reports on stderr.
#ifndef RONNY_CLI_RECORDING_INPUT_HPP
#define RONNY_CLI_RECORDING_INPUT_HPP

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <deque>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "cli/input.hpp"
#include "recording/parser.hpp"

namespace ronny::cli {

class RecordingStream {
public:
    // Reads `input` from where it is; its first `length` bytes were already
    // read into `start`. Before waiting for more input, flushes what the
    // command wrote to stdout, so its output follows a live file.
    explicit RecordingStream(Input &input, const uint8_t *start = nullptr, std::size_t length = 0);

    // The next intact record, or false at the end of the file.
    bool next(recording::Record &record);
    // Reads until the header is known (or cannot be); false when the file
    // is not a readable recording.
    bool readHeader();

    const recording::RecordingParser &parser() const { return parser_; }
    bool readable() const { return parser_.header().has_value(); }
    bool readFailed() const { return readFailed_; }
    int readError() const { return readError_; } // errno of the failed read
    std::size_t recordsRead() const { return recordsRead_; }

private:
    // Reads one more piece of the file; false at its end.
    bool readMore();

    Input &input_;
    recording::RecordingParser parser_;
    std::deque<recording::Record> ready_;
    std::vector<uint8_t> chunk_;
    bool ended_ = false;
    bool readFailed_ = false;
    int readError_ = 0;
    std::size_t recordsRead_ = 0;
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
