#include "mission/phase.hpp"

// The station translates these texts (context "MissionPhase"); the marks let
// Qt's lupdate find them. This library has no Qt: the mark is only a mark.
#ifndef QT_TRANSLATE_NOOP
#define QT_TRANSLATE_NOOP(context, text) text
#endif

namespace ronny::mission {

const char *phaseName(Phase phase) { return ronny_mission_phase_name(static_cast<unsigned>(phase)); }

const char *phaseText(Phase phase)
{
    switch (phase) {
    case Phase::IDLE: return QT_TRANSLATE_NOOP("MissionPhase", "waiting for the start");
    case Phase::ENTER_MAZE: return QT_TRANSLATE_NOOP("MissionPhase", "entering the maze");
    case Phase::SEARCH: return QT_TRANSLATE_NOOP("MissionPhase", "searching");
    case Phase::RETURN: return QT_TRANSLATE_NOOP("MissionPhase", "returning");
    case Phase::GRAB_PACKAGE: return QT_TRANSLATE_NOOP("MissionPhase", "fetching the supplies");
    case Phase::NAVIGATE_TO_GOAL: return QT_TRANSLATE_NOOP("MissionPhase", "delivering");
    case Phase::DROP_PACKAGE: return QT_TRANSLATE_NOOP("MissionPhase", "leaving the supplies");
    case Phase::END: return QT_TRANSLATE_NOOP("MissionPhase", "leaving the maze");
    case Phase::DONE: return QT_TRANSLATE_NOOP("MissionPhase", "done");
    case Phase::ABORTED_MANUAL_SWITCH: return QT_TRANSLATE_NOOP("MissionPhase", "aborted: manual switch");
    case Phase::ABORTED_COLLISION: return QT_TRANSLATE_NOOP("MissionPhase", "aborted: collision");
    case Phase::ABORTED_STALL: return QT_TRANSLATE_NOOP("MissionPhase", "aborted: stall");
    case Phase::MANUAL: return QT_TRANSLATE_NOOP("MissionPhase", "manual");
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
