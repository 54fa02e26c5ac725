#include "mission/timeline.hpp"

namespace ronny::mission {

const char *eventKindName(EventKind kind)
{
    switch (kind) {
    case EventKind::MissionStart: return "mission_start";
    case EventKind::PhaseChange: return "phase";
    case EventKind::StartLine: return "start_line";
    case EventKind::GoalFound: return "goal_found";
    case EventKind::SuppliesPickedUp: return "supplies_picked_up";
    case EventKind::SuppliesDropped: return "supplies_dropped";
    case EventKind::MissionEnd: return "mission_end";
    case EventKind::ModeAutonomous: return "mode_autonomous";
    case EventKind::ModeManual: return "mode_manual";
    case EventKind::LinkSilent: return "link_silent";
    case EventKind::LinkBack: return "link_back";
    case EventKind::Collision: return "collision";
    case EventKind::ImplausibleReadings: return "implausible_readings";
    case EventKind::Calibration: return "calibration";
    case EventKind::SuspectFrames: return "suspect_frames";
    case EventKind::DecoderErrors: return "decoder_errors";
    case EventKind::Damage: return "damage";
    }
    return "?";
}

void Timeline::add(TimelineEvent event)
{
    events_.push_back(std::move(event));
    ++added_;
    if (events_.size() > kMaxEvents) {
        events_.pop_front();
        ++dropped_;
    }
}

void Timeline::addBurst(uint64_t timeUs, EventKind kind, const std::string &text)
{
    for (auto it = events_.rbegin(); it != events_.rend() && timeUs - it->timeUs <= kBurstUs; ++it) {
        if (it->kind == kind) {
            ++it->count;
            return;
        }
    }
    TimelineEvent event;
    event.timeUs = timeUs;
    event.kind = kind;
    event.text = text;
    add(std::move(event));
}

void Timeline::clear() { *this = Timeline(); }

} // namespace ronny::mission
