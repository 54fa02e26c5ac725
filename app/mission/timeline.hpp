// What happened when in a session, for the station's event list, the
// replay bar's marks and the mission report: the start, every phase change,
// the goal, the supplies picked up and left, mode switches, the link going
// silent and coming back, collisions, suspect frames and damage. Bursts of
// one kind of trouble within a second are one event with a count, and the
// list keeps at most kMaxEvents (the oldest go first, counted), so a noisy
// link cannot grow it without bound.
#ifndef RONNY_MISSION_TIMELINE_HPP
#define RONNY_MISSION_TIMELINE_HPP

#include <cstddef>
#include <cstdint>
#include <deque>
#include <string>

#include "mission/phase.hpp"

namespace ronny::mission {

enum class EventKind : uint8_t {
    MissionStart,    // the start button (enter_maze began)
    PhaseChange,     // every phase, with its source
    StartLine,       // the judge's instants: mapping ended, rescue ended
    GoalFound,
    SuppliesPickedUp,
    SuppliesDropped,
    MissionEnd,      // done, aborted, or ended otherwise (text says how)
    ModeAutonomous,  // 0x31
    ModeManual,      // 0x32
    LinkSilent,      // nothing received for a while (or the link was lost)
    LinkBack,
    Collision,       // the robot stopped against a wall (aborted_collision)
    ImplausibleReadings, // 0x38: IR readings the robot could not use, by sensor
    Calibration,     // 0x39 / 0x71: a unit's calibration blank or damaged (defaults in use), a write refused
    SuspectFrames,   // frames no robot can send (the plausibility check)
    DecoderErrors,   // bytes that were no frame
    Damage           // a recording's damaged bytes
};

// "mission_start", "phase", "goal_found", ... (JSON)
const char *eventKindName(EventKind kind);

struct TimelineEvent {
    uint64_t timeUs = 0;   // session time
    EventKind kind = EventKind::PhaseChange;
    std::string text;      // for people: "searching (inferred)", "goal found at (3, 29)"
    Phase phase = Phase::IDLE;              // PhaseChange, MissionEnd
    PhaseSource source = PhaseSource::Reported;
    int count = 1;         // merged events of a burst
};

class Timeline {
public:
    static constexpr std::size_t kMaxEvents = 10000;
    // Events of a burst kind this close to the previous one are merged.
    static constexpr uint64_t kBurstUs = 1'000'000;

    void add(TimelineEvent event);
    // Suspect frames, decoder errors, damage: merged into the last event of
    // the same kind when it is recent.
    void addBurst(uint64_t timeUs, EventKind kind, const std::string &text);

    const std::deque<TimelineEvent> &events() const { return events_; }
    // Events dropped for the bound, and events added in all (a view appends
    // what is new: added() - its own count).
    std::size_t dropped() const { return dropped_; }
    std::size_t added() const { return added_; }
    void clear();

private:
    std::deque<TimelineEvent> events_;
    std::size_t dropped_ = 0;
    std::size_t added_ = 0;
};

} // namespace ronny::mission

#endif
