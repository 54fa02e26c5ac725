// The phases of a mission as the station shows them: the robot's own
// (mission_phase, 0x37, docs/protocol.md) and, for a robot that does not
// report them, the same phases inferred (phase_inference.hpp). One list, the
// protocol table's RONNY_MISSION_PHASES; this file adds words for people.
#ifndef RONNY_MISSION_PHASE_HPP
#define RONNY_MISSION_PHASE_HPP

#include <cstdint>
#include <optional>

#include "protocol/ronny_protocol.h"

namespace ronny::mission {

enum class Phase : uint8_t {
#define RONNY_MISSION_X_PHASE(ident, value, name) ident = value,
    RONNY_MISSION_PHASES(RONNY_MISSION_X_PHASE)
#undef RONNY_MISSION_X_PHASE
};

constexpr int kPhaseCount = RONNY_MISSION_PHASE_COUNT;

// Where a phase came from: the robot said so, or the station worked it out
// from what the robot did (and says "inferred" beside it).
enum class PhaseSource : uint8_t { Reported, Inferred };

// The wire's name: "search", "aborted_collision" (JSON, reports).
const char *phaseName(Phase phase);
// Words for people: "searching", "aborted: collision".
const char *phaseText(Phase phase);
// "reported", "inferred".
const char *sourceName(PhaseSource source);

// The phase of a wire byte; empty for a byte out of range.
std::optional<Phase> phaseOfByte(int value);
// From ENTER_MAZE to END: the robot is on its mission.
bool isRunning(Phase phase);
bool isAborted(Phase phase);
// Running, or finished at the start area: a mission's own phases.
bool isMissionPhase(Phase phase);

// A square of the robot's 33 x 33 map (x the row, y the column).
struct Square {
    int x = 0;
    int y = 0;
    friend bool operator==(Square a, Square b) { return a.x == b.x && a.y == b.y; }
    friend bool operator!=(Square a, Square b) { return !(a == b); }
};

// The start square and the start area south of it, in the robot's map
// (docs/reference/2015-system.md section 5: the robot starts facing north).
constexpr Square kStartSquare{16, 16};
constexpr Square kStartArea{17, 16};

} // namespace ronny::mission

#endif
