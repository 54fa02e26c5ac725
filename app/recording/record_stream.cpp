#include "recording/record_stream.hpp"

#include <cerrno>
#include <system_error>

#include <fcntl.h>
#include <unistd.h>

namespace ronny::recording {

namespace {
constexpr std::size_t kChunkBytes = 64 * 1024;

// Closes the file when the last copy of the reading function goes.
struct FileDescriptor {
    int fd = -1;
    explicit FileDescriptor(int opened) : fd(opened) {}
    ~FileDescriptor() { ::close(fd); }
    FileDescriptor(const FileDescriptor &) = delete;
    FileDescriptor &operator=(const FileDescriptor &) = delete;
};
} // namespace

RecordStream::RecordStream(ReadSome readSome, const uint8_t *start, std::size_t length)
    : readSome_(std::move(readSome)), chunk_(kChunkBytes)
{
    parser_.feed(start, length);
    for (Record &record : parser_.takeRecords())
        ready_.push_back(std::move(record));
}

std::unique_ptr<RecordStream> RecordStream::openFile(const std::string &path)
{
    const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
    if (fd < 0)
        throw std::system_error(errno, std::generic_category(), "cannot open " + path);
    auto file = std::make_shared<FileDescriptor>(fd);
    return std::make_unique<RecordStream>([file](uint8_t *into, std::size_t length) -> long {
        for (;;) {
            const ssize_t got = ::read(file->fd, into, length);
            if (got >= 0 || errno != EINTR)
                return static_cast<long>(got);
        }
    });
}

bool RecordStream::readMore()
{
    if (ended_)
        return false;
    const long got = readSome_(chunk_.data(), chunk_.size());
    if (got > 0) {
        parser_.feed(chunk_.data(), static_cast<std::size_t>(got));
    } else {
        readFailed_ = got < 0;
        readError_ = readFailed_ ? errno : 0;
        parser_.finish();
        ended_ = true;
    }
    for (Record &record : parser_.takeRecords())
        ready_.push_back(std::move(record));
    return true;
}

bool RecordStream::next(Record &record)
{
    while (ready_.empty()) {
        if (!readMore())
            return false;
    }
    record = std::move(ready_.front());
    ready_.pop_front();
    ++recordsRead_;
    return true;
}

bool RecordStream::readHeader()
{
    while (!parser_.header() && !parser_.failed() && readMore()) {
    }
    return readable();
}

} // namespace ronny::recording
