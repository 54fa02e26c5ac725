#include "cli/recording_input.hpp"

#include <cerrno>
#include <cstring>

#include "cli/output.hpp"

namespace ronny::cli {

RecordingStream::RecordingStream(Input &input, const uint8_t *start, std::size_t length)
    : recording::RecordStream(
          [&input](uint8_t *into, std::size_t size) {
              flushOut();
              return input.readSome(into, size);
          },
          start, length)
{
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
