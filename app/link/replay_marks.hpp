// What a replay's seek bar marks and its event list lists: the session's
// mission timeline (mission::Timeline, docs/mission.md), found while the
// recording is read once when it opens. Every decoded event goes through a
// mission::MissionTracker, as the station's models take them while the
// replay plays, so the marks are the very events the window's event list
// shows: the mission's start, each phase, the start line, goal found,
// supplies picked up and dropped, mode switches, the link silent and back,
// collisions, suspect frames, decoder errors and the file's damage. Bursts
// are one event with a count (the timeline merges them), and there are at
// most kMaxMarks marks, so a file full of errors cannot flood the bar.
#ifndef RONNY_LINK_REPLAY_MARKS_HPP
#define RONNY_LINK_REPLAY_MARKS_HPP

#include <QString>
#include <cstdint>
#include <vector>

#include "mission/mission_tracker.hpp"
#include "recording/record.hpp"
#include "recording/timed_event.hpp"

namespace ronny::link {

struct ReplayMark {
    enum class Kind { Mission, ModeChange, GoalFound, LinkLoss, Collision, SuspectFrames, DecoderError, Damage };
    Kind kind = Kind::ModeChange;
    uint64_t timeUs = 0; // session time, as the replay plays it
    QString text;        // for people: "autonomous mode", "searching", ...
    uint64_t count = 1;  // how many such moments this mark stands for
};

// The mark kind of a timeline event.
ReplayMark::Kind markKindOf(mission::EventKind kind);

class ReplayMarks {
public:
    static constexpr std::size_t kMaxMarks = 500;

    // Every record of the file, in order, with its playing time.
    void addRecord(const recording::Record &record);
    // Every decoded event, in order.
    void addEvent(const recording::TimedEvent &event);
    // Damage at the end of the file (no record follows it).
    void addDamageAtEnd(uint64_t timeUs);
    // The file is read: what can be decided now is (a mission cut off, a
    // silence at the end).
    void finish();

    // The events in time order (an inferred phase is known only after it
    // began), the first kMaxMarks of them.
    std::vector<ReplayMark> marks() const;
    // The session's timeline itself, for the event list.
    const mission::Timeline &events() const { return tracker_.timeline(); }

private:
    mission::MissionTracker tracker_;
};

// "mode change", "goal found", ...: the kind in words.
QString markKindName(ReplayMark::Kind kind);
// The mark in words, its kind said once: "goal found", "mode change: manual
// mode", "decoder errors (3 times)".
QString describeMark(const ReplayMark &mark);

} // namespace ronny::link

#endif
