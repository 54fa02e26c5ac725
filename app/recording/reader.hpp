// Reading session files from disk: a whole finished file at once, or a file
// that is still being written, by polling for what it gained.
#ifndef RONNY_RECORDING_READER_HPP
#define RONNY_RECORDING_READER_HPP

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "recording/parser.hpp"
#include "recording/record.hpp"
#include "recording/session_header.hpp"

namespace ronny::recording {

// Everything a finished file holds.
struct Recording {
    std::optional<SessionHeader> header; // missing when the file is not a readable recording
    std::vector<Record> records;         // every intact record, in file order
    std::vector<Damage> damage;          // empty for an intact file
    uint64_t fileSize = 0;

    // Whether anything could be read (the header at least).
    bool readable() const { return header.has_value(); }
    // Session length: the time of the last record (0 without records).
    uint64_t durationUs() const { return records.empty() ? 0 : records.back().timeUs; }
};

// Reads a whole file. Damage is reported in the result, never thrown;
// throws std::system_error only when the file cannot be opened or read.
Recording readRecordingFile(const std::string &path);

// The same for bytes in memory.
Recording parseRecording(const uint8_t *data, std::size_t length);

// Follows a file that may still be growing (the station's current session).
class FileReader {
public:
    // Throws std::system_error when the file cannot be opened.
    explicit FileReader(const std::string &path);
    ~FileReader();
    FileReader(const FileReader &) = delete;
    FileReader &operator=(const FileReader &) = delete;

    // Reads what the file gained since the last call and returns the records
    // it completed. A record still being written stays pending until a later
    // poll completes it. Throws std::system_error on a read error.
    std::vector<Record> poll();

    // Declares the file complete (its writer has closed it): pending bytes
    // become damage. Returns the records a last poll found.
    std::vector<Record> finish();

    const std::optional<SessionHeader> &header() const { return parser_.header(); }
    const std::vector<Damage> &damage() const { return parser_.damage(); }
    bool failed() const { return parser_.failed(); }
    uint64_t bytesRead() const { return parser_.bytesFed(); }
    uint64_t bytesPending() const { return parser_.bytesPending(); }

private:
    std::string path_;
    int fd_ = -1;
    RecordingParser parser_;
};

} // namespace ronny::recording

#endif
