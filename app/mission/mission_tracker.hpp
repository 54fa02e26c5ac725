// The mission as the station follows it: one implementation for the live
// station, the simulator, `ronny emu`, a replay and `ronny report` alike.
// It takes the decoded events of a session in order (both directions, with
// their session times: what StationModels::apply and a recording's
// TimedDecoder give) and keeps
//
// - the phase: the robot's own report (0x37) once one came, else the phase
//   inferred from what the robot does (phase_inference.hpp), marked so;
// - the missions of the session, each from its start to done or aborted:
//   its phases with begin and end, the start button, the judge's instants
//   (line_crossing.hpp), the goal, the supplies picked up and left, the map's
//   explored squares, the rescue drive's squares, the distance driven, the
//   regulator settings in force, collisions;
// - the timeline of events (timeline.hpp).
//
// status(now) gives what the mission strip shows at a session time (the
// live clock, or a replay's position); the score counts with score.hpp and
// the judge's own inputs (manual corrections, the package's distance from
// the goal, a package loaded by hand), which only a person at the track can
// give.
//
// It keeps no clock: times come with the events; status(now) takes the
// time to show. Memory is bounded: the missions of a session are kept up
// to kMaxMissions (the oldest go first), each mission's rescue path to
// kMaxPathSquares, the timeline to its own bound.
#ifndef RONNY_MISSION_MISSION_TRACKER_HPP
#define RONNY_MISSION_MISSION_TRACKER_HPP

#include <cstddef>
#include <cstdint>
#include <deque>
#include <optional>
#include <string>
#include <vector>

#include "mission/line_crossing.hpp"
#include "mission/mission_map.hpp"
#include "mission/odometer.hpp"
#include "mission/phase.hpp"
#include "mission/phase_inference.hpp"
#include "mission/score.hpp"
#include "mission/timeline.hpp"
#include "recording/timed_event.hpp"

namespace ronny::mission {

// One phase of a mission, from its begin to its end (empty while current).
struct PhaseSpan {
    Phase phase = Phase::IDLE;
    PhaseSource source = PhaseSource::Reported;
    uint64_t beginUs = 0;
    std::optional<uint64_t> endUs;
    Square square; // where the robot was when it began
};

struct RegulatorSettings {
    int kpByte = 0; // the wire bytes (units of 32, as 0x36 carries them)
    int kdByte = 0;
    int trim = 0;
    friend bool operator==(const RegulatorSettings &a, const RegulatorSettings &b)
    {
        return a.kpByte == b.kpByte && a.kdByte == b.kdByte && a.trim == b.trim;
    }
};

// What only the judge at the track knows (score.hpp).
struct JudgeInputs {
    int manualCorrections = 0;
    std::optional<double> packageOutsideGoalCm; // empty: not measured
    bool packageLoadedByHand = false;           // no bonus for the pick-up
};

enum class MissionResult {
    Running,    // under way (or the recording ends here: "incomplete")
    Completed,  // back across the start line after the delivery, in time
    OverTime,   // back, but mapping + rescue took longer than 5 minutes
    Finished,   // done without a delivery (no goal found), or without the judge's instants
    Aborted     // the switch, a collision or a stall stopped it
};

const char *resultName(MissionResult result); // "running", "completed", ...

struct Mission {
    uint64_t firstSeenUs = 0;            // its first phase
    std::optional<uint64_t> startUs;     // the start button; empty when the station joined later
    std::vector<PhaseSpan> phases;
    std::optional<uint64_t> mappingEndUs;
    std::optional<uint64_t> rescueEndUs;
    std::optional<Square> goal;
    std::optional<uint64_t> goalFoundUs;
    std::optional<uint64_t> pickedUpUs;
    std::optional<uint64_t> droppedUs;
    std::optional<Square> droppedAt;
    std::optional<uint64_t> endedUs;     // done or aborted
    std::optional<Phase> abortedAs;
    int collisions = 0;
    double distanceMm = 0;               // driven, forwards and backwards
    std::optional<RegulatorSettings> regulatorAtStart;
    std::optional<RegulatorSettings> regulator; // the last one in force
    int regulatorChanges = 0;            // reports that differed from the one before
    std::vector<Square> rescuePath;      // from the start square to the drop
    bool rescuePathCut = false;          // longer than kMaxPathSquares
    MissionMap map;

    Phase phase() const { return phases.empty() ? Phase::IDLE : phases.back().phase; }
    bool ended() const { return endedUs.has_value(); }
    bool suppliesDelivered() const { return droppedAt && goal && *droppedAt == *goal; }
};

// The mission strip at one session time.
struct MissionStatus {
    Phase phase = Phase::IDLE;
    PhaseSource source = PhaseSource::Inferred;
    bool hasMission = false;           // a mission started in this session
    std::optional<double> clockS;      // since the start button, to now or to its end
    std::optional<double> mappingS;    // so far while mapping runs
    bool mappingRunning = false;
    std::optional<double> rescueS;
    bool rescueRunning = false;
    Score score;                       // of the times as they stand
    // The score if the mission ended now, by the same rules: mapping so far
    // + 3 x rescue so far + the penalties known so far - the pick-up bonus
    // once earned (900 s once over the time limit). Empty before the start
    // button; once the mission ended, its final score.
    std::optional<double> scoreSoFarS;
    MissionResult result = MissionResult::Running;
    int squaresExplored = 0;
    std::optional<int> squaresDrivable; // the maze's, when the station knows it
    bool goalFound = false;
    bool suppliesPickedUp = false;
    bool suppliesDelivered = false;
    // The rescue drive against the map: empty until there was one.
    std::optional<bool> shortestPath;   // driven as short as the map's shortest
    bool shortestPathProven = false;    // and no unexplored square could make it shorter
};

class MissionTracker {
public:
    static constexpr std::size_t kMaxMissions = 100;
    static constexpr std::size_t kMaxPathSquares = 4096;
    // Nothing received for this long is the link gone silent (the robot
    // sends its sensor values five times a second).
    static constexpr uint64_t kSilenceUs = 2'000'000;

    void apply(const recording::TimedEvent &event);
    void apply(const std::vector<recording::TimedEvent> &events);
    // A frame the plausibility check refused (it changes nothing else).
    void noteSuspect(uint64_t timeUs, const std::string &reason);
    // A live link went away or came back (the session knows; a recording
    // shows only the silence).
    void noteLink(uint64_t timeUs, bool up, const std::string &why);
    // Damaged bytes of a recording, just before the event at timeUs.
    void noteDamage(uint64_t timeUs, const std::string &description);
    // Nothing more comes (a recording's end): decides what can be decided.
    void finish();
    void clear();

    void setJudgeInputs(const JudgeInputs &inputs) { judge_ = inputs; }
    const JudgeInputs &judgeInputs() const { return judge_; }
    // The maze's drivable squares, when the station knows the maze.
    void setSquaresDrivable(std::optional<int> squares) { squaresDrivable_ = squares; }
    std::optional<int> squaresDrivable() const { return squaresDrivable_; }

    Phase phase() const { return phase_; }
    PhaseSource phaseSource() const { return reported_ ? PhaseSource::Reported : PhaseSource::Inferred; }
    // The session's missions, the oldest first; the last is the current one.
    const std::deque<Mission> &missions() const { return missions_; }
    const Mission *currentMission() const { return missions_.empty() ? nullptr : &missions_.back(); }
    const Timeline &timeline() const { return timeline_; }
    // The time of the latest event (a replay's or a recording's "now").
    std::optional<uint64_t> latestUs() const { return latestUs_; }
    std::optional<RegulatorSettings> regulator() const { return regulator_; }

    MissionStatus status(std::optional<uint64_t> nowUs = std::nullopt) const;
    // The score of a mission with the judge's inputs.
    Score scoreOf(const Mission &mission) const;
    MissionResult resultOf(const Mission &mission) const;
    std::optional<double> mappingTimeS(const Mission &mission) const;
    std::optional<double> rescueTimeS(const Mission &mission) const;

private:
    ScoreInputs scoreInputsOf(const Mission &mission) const;
    void applyReceived(uint64_t timeUs, const ronny::Message &message);
    void followSilence(uint64_t timeUs);
    void changePhase(uint64_t timeUs, Phase phase, Square square, PhaseSource source);
    void beginMission(uint64_t timeUs, Phase phase);
    void enterPhase(Mission &mission, uint64_t timeUs, Phase phase);
    void leavePhase(Mission &mission, uint64_t timeUs, Phase phase);
    void endMission(Mission &mission, uint64_t timeUs, Phase phase);
    void onPosition(uint64_t timeUs, Square square);
    void onOdometry(uint64_t timeUs, int distanceMm, uint64_t longestRelayUs);
    void onTape(uint64_t timeUs);
    void onRegulator(const RegulatorSettings &settings);
    void onImplausibleReadings(uint64_t timeUs, int sensors);
    void onCalibration(uint64_t timeUs, ronny_module unit, const CalibrationFields &fields);
    void decideCrossings(bool final);
    Mission *running();
    void addEvent(uint64_t timeUs, EventKind kind, std::string text, Phase phase = Phase::IDLE);

    PhaseInference inference_;
    std::vector<PhaseChange> inferred_;
    bool reported_ = false;
    Phase phase_ = Phase::IDLE;
    PhaseSource phaseSourceOfCurrent_ = PhaseSource::Inferred;
    Square position_ = kStartArea;
    std::optional<uint64_t> lastReceivedUs_;
    std::optional<uint64_t> latestUs_;
    bool silent_ = false;
    Odometer odometer_;
    std::optional<LineCrossing> mappingLine_;
    std::optional<LineCrossing> rescueLine_;
    bool mappingLegOver_ = false; // the grab ended: no tape of its crossing can come
    std::optional<uint64_t> lastStartSquareUs_; // the robot last at the start square
    std::optional<RegulatorSettings> regulator_;
    std::deque<Mission> missions_;
    std::size_t missionsDropped_ = 0;
    Timeline timeline_;
    JudgeInputs judge_;
    std::optional<int> squaresDrivable_;
};

} // namespace ronny::mission

#endif
