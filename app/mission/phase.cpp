#include "mission/phase.hpp"

namespace ronny::mission {

const char *phaseName(Phase phase) { return ronny_mission_phase_name(static_cast<unsigned>(phase)); }

const char *phaseText(Phase phase)
{
    switch (phase) {
    case Phase::IDLE: return "waiting for the start";
    case Phase::ENTER_MAZE: return "entering the maze";
    case Phase::SEARCH: return "searching";
    case Phase::RETURN: return "returning";
    case Phase::GRAB_PACKAGE: return "fetching the supplies";
    case Phase::NAVIGATE_TO_GOAL: return "delivering";
    case Phase::DROP_PACKAGE: return "leaving the supplies";
    case Phase::END: return "leaving the maze";
    case Phase::DONE: return "done";
    case Phase::ABORTED_MANUAL_SWITCH: return "aborted: manual switch";
    case Phase::ABORTED_COLLISION: return "aborted: collision";
    case Phase::ABORTED_STALL: return "aborted: stall";
    case Phase::MANUAL: return "manual";
    }
    return "?";
}

const char *sourceName(PhaseSource source) { return source == PhaseSource::Reported ? "reported" : "inferred"; }

std::optional<Phase> phaseOfByte(int value)
{
    if (value < 0 || value >= kPhaseCount)
        return std::nullopt;
    return static_cast<Phase>(value);
}

bool isRunning(Phase phase)
{
    const auto value = static_cast<int>(phase);
    return value >= static_cast<int>(Phase::ENTER_MAZE) && value <= static_cast<int>(Phase::END);
}

bool isAborted(Phase phase)
{
    return phase == Phase::ABORTED_MANUAL_SWITCH || phase == Phase::ABORTED_COLLISION ||
           phase == Phase::ABORTED_STALL;
}

bool isMissionPhase(Phase phase) { return isRunning(phase) || phase == Phase::DONE || isAborted(phase); }

} // namespace ronny::mission
