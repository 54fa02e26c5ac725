#include "recording/reader.hpp"

#include <cerrno>
#include <system_error>

#include <fcntl.h>
#include <unistd.h>

namespace ronny::recording {
namespace {

Recording collect(RecordingParser &parser)
{
    Recording recording;
    recording.header = parser.header();
    recording.records = parser.takeRecords();
    recording.damage = parser.damage();
    recording.fileSize = parser.bytesFed();
    return recording;
}

} // namespace

Recording readRecordingFile(const std::string &path)
{
    FileReader reader(path);
    std::vector<Record> records = reader.poll();
    std::vector<Record> last = reader.finish();
    records.insert(records.end(), std::make_move_iterator(last.begin()),
                   std::make_move_iterator(last.end()));
    Recording recording;
    recording.header = reader.header();
    recording.records = std::move(records);
    recording.damage = reader.damage();
    recording.fileSize = reader.bytesRead();
    return recording;
}

Recording parseRecording(const uint8_t *data, std::size_t length)
{
    RecordingParser parser;
    parser.feed(data, length);
    parser.finish();
    return collect(parser);
}

FileReader::FileReader(const std::string &path) : path_(path)
{
    fd_ = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
    if (fd_ < 0)
        throw std::system_error(errno, std::generic_category(), "cannot open " + path);
}

FileReader::~FileReader()
{
    if (fd_ >= 0)
        ::close(fd_);
}

std::vector<Record> FileReader::poll()
{
    uint8_t chunk[64 * 1024];
    for (;;) {
        const ssize_t got = ::read(fd_, chunk, sizeof chunk);
        if (got < 0 && errno == EINTR)
            continue;
        if (got < 0)
            throw std::system_error(errno, std::generic_category(), "cannot read " + path_);
        if (got == 0)
            break; // the end for now; a growing file gives more on a later read
        parser_.feed(chunk, static_cast<std::size_t>(got));
    }
    return parser_.takeRecords();
}

std::vector<Record> FileReader::finish()
{
    std::vector<Record> records = poll();
    parser_.finish();
    std::vector<Record> last = parser_.takeRecords();
    records.insert(records.end(), std::make_move_iterator(last.begin()),
                   std::make_move_iterator(last.end()));
    return records;
}

} // namespace ronny::recording
