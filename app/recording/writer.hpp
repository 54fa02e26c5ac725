// Writes a session file as the session happens. Every chunk goes to the
// operating system with write(2) before append() returns; nothing waits in a
// user-space buffer, so a crash or kill -9 of the program loses nothing that
// append() reported as written. (syncToDisk() also survives power loss.)
//
// Use from one thread at a time (the station uses it from its link thread).
#ifndef RONNY_RECORDING_WRITER_HPP
#define RONNY_RECORDING_WRITER_HPP

#include <chrono>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "recording/record.hpp"
#include "recording/session_header.hpp"

namespace ronny::recording {

class Writer {
public:
    enum class Mode {
        CreateNew,  // fail when the path exists (session files named by date and time)
        NoClobber,  // fail when a regular file exists; a device or a pipe (/dev/null,
                    // /dev/stdout, a FIFO) is written to, as the shell's noclobber does
        Replace     // truncate an existing file (an output path given with --force)
    };

    // Creates the file and writes the header. An empty appVersion becomes this
    // build's version; startUnixUs 0 becomes the wall clock now. The session
    // clock (the records' times) starts now as well.
    // Throws std::system_error when the file cannot be created or its header
    // written: its code is the system's (EEXIST, ENOSPC, ...), its what() is
    // "PATH: REASON". A file made here whose header could not be written is
    // removed again (a full disk leaves no empty or headless file behind).
    // Throws std::invalid_argument when a header text cannot be stored.
    Writer(const std::string &path, SessionHeader header, Mode mode = Mode::CreateNew);
    ~Writer();
    Writer(const Writer &) = delete;
    Writer &operator=(const Writer &) = delete;

    // Records a chunk at the session time now. False when it could not be
    // written (see error()); after a failure nothing more is written, and the
    // part of a record that was written is cut off again, so the file stays
    // intact up to the failure.
    bool append(Direction direction, const uint8_t *data, std::size_t length);
    bool append(Direction direction, const std::vector<uint8_t> &bytes);
    // Records a chunk at a given session time, e.g. one the link took on
    // arrival (sessionTimeUs()) or a simulator's clock. Chunks longer than
    // format::kMaxRecordData become several records with the same time.
    bool appendAt(Direction direction, uint64_t timeUs, const uint8_t *data, std::size_t length);

    // Microseconds from the session start to a steady_clock time point (0 before the start).
    uint64_t sessionTimeUs(std::chrono::steady_clock::time_point when) const;

    // Asks the kernel to put the written bytes on the disk (fdatasync).
    bool syncToDisk();

    // Closes the file; append() fails afterwards. The destructor closes too.
    void close();

    const SessionHeader &header() const { return header_; }
    const std::string &path() const { return path_; }
    uint64_t bytesWritten() const { return bytesWritten_; }
    // "PATH: REASON", empty while all is well; errorCode() is the errno (0 then).
    const std::string &error() const { return error_; }
    int errorCode() const { return errorCode_; }

private:
    void open(Mode mode);
    bool writeAll(const uint8_t *data, std::size_t length);
    void fail(int code);

    std::string path_;
    SessionHeader header_;
    std::chrono::steady_clock::time_point start_;
    int fd_ = -1;
    bool created_ = false; // the file did not exist before
    uint64_t bytesWritten_ = 0;
    std::string error_;
    int errorCode_ = 0;
    std::vector<uint8_t> scratch_; // one record's bytes, reused
};

// The version this library was built with, e.g. "0.1.0".
const char *buildVersion();

} // namespace ronny::recording

#endif
