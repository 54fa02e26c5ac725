#include "cli/recording_input.hpp"

#include <vector>

#include "recording/parser.hpp"

namespace ronny::cli {

recording::Recording readRecordingStream(std::FILE *file, const uint8_t *start, std::size_t length,
                                         bool &readFailed)
{
    recording::RecordingParser parser;
    parser.feed(start, length);
    recording::Recording recording;
    std::vector<uint8_t> chunk(64 * 1024);
    std::size_t got;
    while ((got = std::fread(chunk.data(), 1, chunk.size(), file)) > 0) {
        parser.feed(chunk.data(), got);
        auto records = parser.takeRecords();
        recording.records.insert(recording.records.end(), std::make_move_iterator(records.begin()),
                                 std::make_move_iterator(records.end()));
    }
    readFailed = std::ferror(file) != 0;
    parser.finish();
    auto last = parser.takeRecords();
    recording.records.insert(recording.records.end(), std::make_move_iterator(last.begin()),
                             std::make_move_iterator(last.end()));
    recording.header = parser.header();
    recording.damage = parser.damage();
    recording.fileSize = parser.bytesFed();
    return recording;
}

bool reportDamage(const char *command, const std::string &name,
                  const recording::Recording &recording, bool readFailed)
{
    for (const recording::Damage &damage : recording.damage)
        std::fprintf(stderr, "ronny %s: %s: %s\n", command, name.c_str(),
                     recording::describe(damage).c_str());
    if (readFailed)
        std::fprintf(stderr, "ronny %s: %s: read error after %lu bytes\n", command, name.c_str(),
                     static_cast<unsigned long>(recording.fileSize));
    if (!recording.readable()) {
        std::fprintf(stderr, "ronny %s: %s: nothing could be read\n", command, name.c_str());
        return false;
    }
    if (!recording.damage.empty())
        std::fprintf(stderr, "ronny %s: %s: using the %zu intact records\n", command,
                     name.c_str(), recording.records.size());
    return true;
}

std::optional<recording::Recording> loadRecording(const char *command, const std::string &path)
{
    Input input(path);
    if (!input.ok()) {
        std::fprintf(stderr, "ronny %s: cannot read %s\n", command, input.error().c_str());
        return std::nullopt;
    }
    bool readFailed = false;
    recording::Recording recording = readRecordingStream(input.file(), nullptr, 0, readFailed);
    if (!reportDamage(command, input.name(), recording, readFailed))
        return std::nullopt;
    return recording;
}

} // namespace ronny::cli
