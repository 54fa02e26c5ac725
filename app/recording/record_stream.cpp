#include "recording/record_stream.hpp"

#include <cerrno>

#include <unistd.h>

namespace ronny::recording {

namespace {
constexpr std::size_t kChunkBytes = 64 * 1024;
} // namespace

RecordStream::RecordStream(ReadSome readSome, const uint8_t *start, std::size_t length)
    : readSome_(std::move(readSome)), chunk_(kChunkBytes)
{
    parser_.feed(start, length);
    for (Record &record : parser_.takeRecords())
        ready_.push_back(std::move(record));
}

RecordStream::ReadSome RecordStream::readingDescriptor(int fd)
{
    return [fd](uint8_t *into, std::size_t length) -> long {
        for (;;) {
            const ssize_t got = ::read(fd, into, length);
            if (got >= 0 || errno != EINTR)
                return static_cast<long>(got);
        }
    };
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
