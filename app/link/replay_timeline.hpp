// What a replay knows of its recording as a whole, learnt by reading the
// file once when it opens (record by record, see ReplayCursor): the header,
// the session's length, the damage, the session's mission timeline (the
// event list) and the seek bar's marks, which are the same events. None of
// the records is kept: the replay reads them again as it plays.
#ifndef RONNY_LINK_REPLAY_TIMELINE_HPP
#define RONNY_LINK_REPLAY_TIMELINE_HPP

#include <QString>
#include <atomic>
#include <cstdint>
#include <optional>
#include <vector>

#include "link/replay_cursor.hpp"
#include "link/replay_marks.hpp"
#include "recording/record.hpp"
#include "recording/session_header.hpp"

namespace ronny::link {

// How a scan on another thread is followed and stopped: the bytes read so
// far, and a flag that stops it at the next event.
struct ScanControl {
    std::atomic<bool> cancelled{false};
    std::atomic<uint64_t> bytesRead{0};
};

class ReplayTimeline {
public:
    // Reads a whole recording through `cursor` (left at its end), or up to
    // control->cancelled (then what was read: an incomplete timeline).
    static ReplayTimeline scan(ReplayCursor &cursor, ScanControl *control = nullptr);
    // Opens and reads a file. Nothing (and the reason in `error`) when it
    // cannot be opened or is not a readable recording; a damaged file reads
    // up to and around its damage, which damage() reports.
    static std::optional<ReplayTimeline> load(const QString &path, QString *error);

    const recording::SessionHeader &header() const { return header_; }
    // The first damaged stretches (recording::RecordingParser::kMaxDamageKept),
    // and how many there are in all.
    const std::vector<recording::Damage> &damage() const { return damage_; }
    uint64_t damageCount() const { return damageCount_; }
    // The session's length: the playing time of its last record.
    uint64_t durationUs() const { return durationUs_; }
    // Decoded messages and decoder errors of both directions.
    std::size_t eventCount() const { return eventCount_; }
    uint64_t fileSize() const { return fileSize_; }
    const std::vector<ReplayMark> &marks() const { return marks_; }
    const mission::Timeline &events() const { return events_; }

private:
    recording::SessionHeader header_;
    std::vector<recording::Damage> damage_;
    uint64_t damageCount_ = 0;
    uint64_t durationUs_ = 0;
    std::size_t eventCount_ = 0;
    uint64_t fileSize_ = 0;
    std::vector<ReplayMark> marks_;
    mission::Timeline events_;
};

} // namespace ronny::link

#endif
