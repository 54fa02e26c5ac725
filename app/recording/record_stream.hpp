// Reading a recording record by record as its bytes are read, from any byte
// source (a file, stdin): memory stays the same whatever the file's size.
// The recording commands (decode, export, replay) and the station's replay
// read recordings through it.
#ifndef RONNY_RECORDING_RECORD_STREAM_HPP
#define RONNY_RECORDING_RECORD_STREAM_HPP

#include <cstddef>
#include <cstdint>
#include <deque>
#include <functional>
#include <vector>

#include "recording/parser.hpp"

namespace ronny::recording {

class RecordStream {
public:
    // Reads up to `length` bytes into `into`: the count, 0 at the end, or a
    // negative number on a read error (with errno set).
    using ReadSome = std::function<long(uint8_t *into, std::size_t length)>;

    // Reads from `readSome`; the first `length` bytes of the file were
    // already read into `start`.
    explicit RecordStream(ReadSome readSome, const uint8_t *start = nullptr, std::size_t length = 0);

    // Reads an open file descriptor (the caller keeps it open), going on
    // after an interrupted read.
    static ReadSome readingDescriptor(int fd);

    // The next intact record, or false at the end of the file.
    bool next(Record &record);
    // Reads until the header is known (or cannot be); false when the file
    // is not a readable recording.
    bool readHeader();

    const RecordingParser &parser() const { return parser_; }
    bool readable() const { return parser_.header().has_value(); }
    bool readFailed() const { return readFailed_; }
    int readError() const { return readError_; } // errno of the failed read
    std::size_t recordsRead() const { return recordsRead_; }

private:
    // Reads one more piece of the file; false at its end.
    bool readMore();

    ReadSome readSome_;
    RecordingParser parser_;
    std::deque<Record> ready_;
    std::vector<uint8_t> chunk_;
    bool ended_ = false;
    bool readFailed_ = false;
    int readError_ = 0;
    std::size_t recordsRead_ = 0;
};

} // namespace ronny::recording

#endif
