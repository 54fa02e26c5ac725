#include "recording/event_file.hpp"

#include <cerrno>
#include <cstring>
#include <vector>

#include <fcntl.h>
#include <unistd.h>

#include "recording/record_stream.hpp"
#include "recording/timed_decoder.hpp"

namespace ronny::recording {

ronny_dialect dialectOf(const SessionHeader &header)
{
    const auto name = header.setting("dialect");
    return name && *name == "2015" ? RONNY_DIALECT_2015 : RONNY_DIALECT_STANDARD;
}

namespace {
// Closes the file however reading ends.
struct OpenFile {
    explicit OpenFile(const std::string &path) : fd(::open(path.c_str(), O_RDONLY | O_CLOEXEC)) {}
    ~OpenFile()
    {
        if (fd >= 0) {
            ::close(fd);
        }
    }
    OpenFile(const OpenFile &) = delete;
    OpenFile &operator=(const OpenFile &) = delete;
    int fd;
};

std::string firstDamage(const RecordStream &stream)
{
    if (stream.readFailed()) {
        return std::string("cannot read the file: ") + std::strerror(stream.readError());
    }
    const auto &damage = stream.parser().damage();
    return damage.empty() ? std::string() : describe(damage.front());
}
} // namespace

EventFileResult readEventFile(const std::string &path, const std::function<bool(const TimedEvent &)> &onEvent)
{
    EventFileResult result;
    OpenFile file(path);
    if (file.fd < 0) {
        result.problem = std::string("cannot open the file: ") + std::strerror(errno);
        return result;
    }
    RecordStream stream(RecordStream::readingDescriptor(file.fd));
    if (!stream.readHeader()) {
        const std::string why = firstDamage(stream);
        result.problem = why.empty() ? std::string("not a session recording") : why;
        return result;
    }
    result.header = stream.parser().header();
    TimedDecoder decoder(dialectOf(*result.header));
    std::vector<TimedEvent> events;
    Record record;
    bool more = true;
    while (more) {
        events.clear();
        more = stream.next(record);
        if (more) {
            decoder.feed(record, events);
        } else {
            decoder.finish(events);
        }
        for (const TimedEvent &event : events) {
            ++result.events;
            if (!onEvent(event)) {
                result.stopped = true;
                more = false;
                break;
            }
        }
    }
    result.problem = firstDamage(stream);
    result.damageCount = stream.parser().damageCount();
    return result;
}

} // namespace ronny::recording
