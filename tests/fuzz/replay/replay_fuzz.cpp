// libFuzzer target for the station's replay of a file (app/link):
// ReplayCursor reading it record by record, ReplayTimeline::scan (the one
// read a replay makes when it opens, which ReplayScan runs on its thread)
// and the seek bar's ReplayMarks. The input is written to a file. Whatever
// it holds, the replay opens exactly when the reader finds a header; the
// scan sees every event the cursor hands out, the same ones again after a
// restart; the damage is the reader's; the marks stay within kMaxMarks and
// within the session's length.
#include <QString>

#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include <fcntl.h>
#include <unistd.h>

#include "link/replay_cursor.hpp"
#include "link/replay_marks.hpp"
#include "link/replay_timeline.hpp"
#include "recording/reader.hpp"

using namespace ronny;

namespace {

void check(bool condition)
{
    if (!condition)
        std::abort();
}

const std::string &replayScratchPath()
{
    static const std::string path =
        (std::filesystem::temp_directory_path() / ("ronny-replay-fuzz-" + std::to_string(::getpid()) + ".ronnyrec"))
            .string();
    return path;
}

void writeReplayFile(const uint8_t *data, std::size_t size)
{
    const int fd = ::open(replayScratchPath().c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0600);
    check(fd >= 0);
    while (size > 0) {
        const ssize_t written = ::write(fd, data, size);
        check(written > 0);
        data += written;
        size -= static_cast<std::size_t>(written);
    }
    ::close(fd);
}

// Every event the cursor hands out, taken one by one as a replay plays them.
std::size_t playToTheEnd(link::ReplayCursor &cursor)
{
    link::DecodedBatch batch;
    std::size_t events = 0;
    while (cursor.peek()) {
        cursor.take(batch);
        ++events;
        if (batch.events.size() >= 2048)
            batch.events.clear();
    }
    return events;
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t *data, std::size_t size)
{
    writeReplayFile(data, size);
    const recording::Recording whole = recording::parseRecording(data, size);
    const QString path = QString::fromStdString(replayScratchPath());
    QString error;
    std::unique_ptr<link::ReplayCursor> cursor = link::ReplayCursor::open(path, &error);
    check(static_cast<bool>(cursor) == whole.readable());
    check(cursor || !error.isEmpty());
    if (!cursor)
        return 0;

    const link::ReplayTimeline timeline = link::ReplayTimeline::scan(*cursor);
    check(timeline.fileSize() == size);
    check(timeline.damageCount() == whole.damage.size());
    check(timeline.damage().size() <= timeline.damageCount());
    check(timeline.marks().size() <= link::ReplayMarks::kMaxMarks);
    for (const link::ReplayMark &mark : timeline.marks()) {
        check(mark.timeUs <= timeline.durationUs());
        check(mark.count >= 1 && !mark.text.isEmpty());
    }
    check(cursor->peek() == nullptr); // the scan left it at the end
    check(cursor->eventsHeld() == 0);

    cursor->restart();
    check(playToTheEnd(*cursor) == timeline.eventCount());
    return 0;
}
