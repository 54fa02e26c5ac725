#include "cli/recording_input.hpp"

#include <cerrno>
#include <cstring>

#include "cli/output.hpp"

namespace ronny::cli {

RecordingStream::RecordingStream(Input &input, const uint8_t *start, std::size_t length)
    : input_(input), chunk_(64 * 1024)
{
    parser_.feed(start, length);
    for (recording::Record &record : parser_.takeRecords())
        ready_.push_back(std::move(record));
}

bool RecordingStream::readMore()
{
    if (ended_)
        return false;
    flushOut();
    const long got = input_.readSome(chunk_.data(), chunk_.size());
    if (got > 0) {
        parser_.feed(chunk_.data(), static_cast<std::size_t>(got));
    } else {
        readFailed_ = got < 0;
        readError_ = readFailed_ ? errno : 0;
        parser_.finish();
        ended_ = true;
    }
    for (recording::Record &record : parser_.takeRecords())
        ready_.push_back(std::move(record));
    return true;
}

bool RecordingStream::next(recording::Record &record)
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

bool RecordingStream::readHeader()
{
    while (!parser_.header() && !parser_.failed() && readMore()) {
    }
    return readable();
}

bool reportDamage(const char *command, const std::string &name, const RecordingStream &stream)
{
    const recording::RecordingParser &parser = stream.parser();
    for (const recording::Damage &damage : parser.damage())
        std::fprintf(stderr, "ronny %s: %s: %s\n", command, name.c_str(), recording::describe(damage).c_str());
    if (parser.damageCount() > parser.damage().size())
        std::fprintf(stderr, "ronny %s: %s: %llu more damaged stretches not shown\n", command, name.c_str(),
                     static_cast<unsigned long long>(parser.damageCount() - parser.damage().size()));
    if (stream.readFailed())
        std::fprintf(stderr, "ronny %s: %s: read error after %llu bytes: %s\n", command, name.c_str(),
                     static_cast<unsigned long long>(parser.bytesFed()), std::strerror(stream.readError()));
    if (!stream.readable()) {
        std::fprintf(stderr, "ronny %s: %s: nothing could be read\n", command, name.c_str());
        return false;
    }
    if (parser.damageCount() > 0)
        std::fprintf(stderr, "ronny %s: %s: using the %zu intact records\n", command, name.c_str(),
                     stream.recordsRead());
    return true;
}

std::optional<OpenedRecording> openRecording(const char *command, const std::string &path)
{
    OpenedRecording opened;
    opened.input = std::make_unique<Input>(path);
    if (!opened.input->ok()) {
        std::fprintf(stderr, "ronny %s: cannot read %s\n", command, opened.input->error().c_str());
        return std::nullopt;
    }
    opened.stream = std::make_unique<RecordingStream>(*opened.input);
    if (!opened.stream->readHeader()) {
        reportDamage(command, opened.input->name(), *opened.stream);
        return std::nullopt;
    }
    return opened;
}

} // namespace ronny::cli
