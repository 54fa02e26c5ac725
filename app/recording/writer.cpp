#include "recording/writer.hpp"

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <system_error>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include "recording/format.hpp"
#include "recording/record_encoding.hpp"
#include "recording/wall_clock.hpp"
#include "version/ronny_version.h"

namespace ronny::recording {

const char *buildVersion() { return RONNY_VERSION; }

Writer::Writer(const std::string &path, SessionHeader header, Mode mode)
    : path_(path), header_(std::move(header)), start_(std::chrono::steady_clock::now())
{
    if (header_.appVersion.empty())
        header_.appVersion = buildVersion();
    if (header_.startUnixUs == 0)
        header_.startUnixUs = wallClockNowUs();
    header_.formatVersion = format::kVersion;
    const std::vector<uint8_t> headerBytes = encodeHeader(header_); // may throw invalid_argument

    open(mode);
    if (!writeAll(headerBytes.data(), headerBytes.size())) {
        close();
        if (created_)
            ::unlink(path_.c_str());
        throw std::system_error(errorCode_, std::generic_category(), path_);
    }
}

void Writer::open(Mode mode)
{
    constexpr int kWrite = O_WRONLY | O_CLOEXEC;
    fd_ = ::open(path_.c_str(), kWrite | O_CREAT | O_EXCL, 0644);
    created_ = fd_ >= 0;
    if (fd_ < 0 && errno == EEXIST && mode != Mode::CreateNew) {
        fd_ = ::open(path_.c_str(), kWrite | (mode == Mode::Replace ? O_TRUNC : 0));
        struct stat status {};
        if (fd_ >= 0 && mode == Mode::NoClobber && ::fstat(fd_, &status) == 0 && S_ISREG(status.st_mode)) {
            ::close(fd_);
            fd_ = -1;
            errno = EEXIST;
        }
    }
    if (fd_ < 0)
        throw std::system_error(errno, std::generic_category(), path_);
}

Writer::~Writer() { close(); }

bool Writer::append(Direction direction, const uint8_t *data, std::size_t length)
{
    return appendAt(direction, sessionTimeUs(std::chrono::steady_clock::now()), data, length);
}

bool Writer::append(Direction direction, const std::vector<uint8_t> &bytes)
{
    return append(direction, bytes.data(), bytes.size());
}

bool Writer::appendAt(Direction direction, uint64_t timeUs, const uint8_t *data,
                      std::size_t length)
{
    if (fd_ < 0) {
        if (error_.empty()) {
            error_ = path_ + ": the recording is closed";
            errorCode_ = EBADF;
        }
        return false;
    }
    if (!error_.empty())
        return false;
    while (length > 0) {
        const std::size_t piece = std::min(length, format::kMaxRecordData);
        scratch_.clear();
        encodeRecord(scratch_, direction, timeUs, data, piece);
        // One write per record, so a record is never interleaved with another.
        const uint64_t recordStart = bytesWritten_;
        if (!writeAll(scratch_.data(), scratch_.size())) {
            // A full disk took part of the record: cut it off, so the file
            // ends with its last whole record (a device cannot be cut; no matter).
            if (bytesWritten_ != recordStart && ::ftruncate(fd_, static_cast<off_t>(recordStart)) == 0)
                bytesWritten_ = recordStart;
            return false;
        }
        data += piece;
        length -= piece;
    }
    return true;
}

uint64_t Writer::sessionTimeUs(std::chrono::steady_clock::time_point when) const
{
    if (when <= start_)
        return 0;
    return static_cast<uint64_t>(
        std::chrono::duration_cast<std::chrono::microseconds>(when - start_).count());
}

bool Writer::syncToDisk()
{
    if (fd_ < 0 || !error_.empty())
        return false;
    if (::fdatasync(fd_) != 0) {
        fail(errno);
        return false;
    }
    return true;
}

void Writer::close()
{
    if (fd_ >= 0)
        ::close(fd_);
    fd_ = -1;
}

void Writer::fail(int code)
{
    errorCode_ = code;
    error_ = path_ + ": " + std::strerror(code);
}

bool Writer::writeAll(const uint8_t *data, std::size_t length)
{
    while (length > 0) {
        const ssize_t written = ::write(fd_, data, length);
        if (written < 0 && errno == EINTR)
            continue;
        if (written <= 0) {
            fail(written < 0 ? errno : EIO); // 0 bytes written: the device takes no more
            return false;
        }
        data += written;
        length -= static_cast<std::size_t>(written);
        bytesWritten_ += static_cast<uint64_t>(written);
    }
    return true;
}

} // namespace ronny::recording
