#include "mission/mission_tracker.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace ronny::mission {

namespace {

template <ronny_msg_id Id> Square squareIn(const ronny::Message &message)
{
    const auto &fields = ronny::as<Id>(message);
    return Square{fields.x, fields.y};
}

std::string squareText(Square square)
{
    return "(" + std::to_string(square.x) + ", " + std::to_string(square.y) + ")";
}

std::string secondsText(double seconds)
{
    char text[32];
    std::snprintf(text, sizeof text, "%.1f s", seconds);
    return text;
}

double secondsBetween(uint64_t fromUs, uint64_t toUs)
{
    return toUs >= fromUs ? static_cast<double>(toUs - fromUs) / 1e6 : -static_cast<double>(fromUs - toUs) / 1e6;
}

} // namespace

const char *resultName(MissionResult result)
{
    switch (result) {
    case MissionResult::Running: return "running";
    case MissionResult::Completed: return "completed";
    case MissionResult::OverTime: return "over_time";
    case MissionResult::Finished: return "finished";
    case MissionResult::Aborted: return "aborted";
    }
    return "?";
}

// ---- events in ---------------------------------------------------------------

void MissionTracker::apply(const std::vector<recording::TimedEvent> &events)
{
    for (const recording::TimedEvent &event : events)
        apply(event);
}

void MissionTracker::apply(const recording::TimedEvent &timed)
{
    latestUs_ = std::max(latestUs_.value_or(0), timed.timeUs);
    if (timed.direction != recording::Direction::Received)
        return; // what the station sent changes the mission only through the robot's answers
    followSilence(timed.timeUs);
    if (timed.event.isError) {
        timeline_.addBurst(timed.timeUs, EventKind::DecoderErrors, "bytes that were no frame");
        return;
    }
    applyReceived(timed.timeUs, timed.event.message);
    inferred_.clear();
    inference_.apply(timed.timeUs, timed.event.message, inferred_);
    if (!reported_) {
        for (const PhaseChange &change : inferred_)
            changePhase(change.timeUs, change.phase, change.square, PhaseSource::Inferred);
    }
    decideCrossings(false);
}

void MissionTracker::followSilence(uint64_t timeUs)
{
    if (lastReceivedUs_ && timeUs > *lastReceivedUs_ && timeUs - *lastReceivedUs_ >= kSilenceUs) {
        const double seconds = secondsBetween(*lastReceivedUs_, timeUs);
        addEvent(*lastReceivedUs_, EventKind::LinkSilent, "nothing received for " + secondsText(seconds));
        addEvent(timeUs, EventKind::LinkBack, "the robot is heard again");
    }
    lastReceivedUs_ = timeUs;
}

void MissionTracker::applyReceived(uint64_t timeUs, const ronny::Message &message)
{
    Mission *mission = missions_.empty() ? nullptr : &missions_.back();
    switch (ronny::idOf(message)) {
    case RONNY_MSG_MISSION_PHASE: {
        const auto &fields = ronny::as<RONNY_MSG_MISSION_PHASE>(message);
        const std::optional<Phase> phase = phaseOfByte(fields.phase);
        if (!phase)
            break; // the decoder refuses these; a hand-made message may not
        reported_ = true;
        const Square square{fields.x, fields.y};
        changePhase(timeUs, *phase, square, PhaseSource::Reported);
        onPosition(timeUs, square);
        break;
    }
    case RONNY_MSG_AUTONOMOUS_MODE:
        addEvent(timeUs, EventKind::ModeAutonomous, "the switch says autonomous");
        break;
    case RONNY_MSG_MANUAL_MODE:
        addEvent(timeUs, EventKind::ModeManual, "the switch says manual");
        break;
    case RONNY_MSG_POSITION:
        onPosition(timeUs, squareIn<RONNY_MSG_POSITION>(message));
        break;
    case RONNY_MSG_MAPPED_SQUARE:
        if (mission)
            mission->map.markDrivable(squareIn<RONNY_MSG_MAPPED_SQUARE>(message));
        break;
    case RONNY_MSG_MAPPED_WALL:
        if (mission)
            mission->map.markWall(squareIn<RONNY_MSG_MAPPED_WALL>(message));
        break;
    case RONNY_MSG_MAPPED_GOAL: {
        const Square goal = squareIn<RONNY_MSG_MAPPED_GOAL>(message);
        if (mission)
            mission->map.markDrivable(goal);
        if (Mission *live = running(); live && !live->goal) {
            live->goal = goal;
            live->goalFoundUs = timeUs;
            addEvent(timeUs, EventKind::GoalFound, "goal found at " + squareText(goal));
        }
        break;
    }
    case RONNY_MSG_ODOMETRY:
        onOdometry(timeUs, ronny::as<RONNY_MSG_ODOMETRY>(message).distance_mm, Odometer::kLongestRelayUs);
        break;
    case RONNY_MSG_ODOMETRY_2015:
        onOdometry(timeUs, ronny::as<RONNY_MSG_ODOMETRY_2015>(message).distance_mm, Odometer::kLongestRelay2015Us);
        break;
    case RONNY_MSG_TAPE_FOUND:
        onTape(timeUs);
        break;
    case RONNY_MSG_IMPLAUSIBLE_READINGS:
        onImplausibleReadings(timeUs, ronny::as<RONNY_MSG_IMPLAUSIBLE_READINGS>(message).value);
        break;
    case RONNY_MSG_CONTROL_CALIBRATION:
        onCalibration(timeUs, RONNY_MODULE_CONTROL, ronny::as<RONNY_MSG_CONTROL_CALIBRATION>(message));
        break;
    case RONNY_MSG_SENSOR_CALIBRATION:
        onCalibration(timeUs, RONNY_MODULE_SENSOR, ronny::as<RONNY_MSG_SENSOR_CALIBRATION>(message));
        break;
    case RONNY_MSG_REGULATOR_SETTINGS: {
        const auto &fields = ronny::as<RONNY_MSG_REGULATOR_SETTINGS>(message);
        onRegulator({fields.kp, fields.kd, fields.trim});
        break;
    }
    default:
        break;
    }
}

// The robot's control unit could not use these sensors' readings (0x38,
// firmware/core/control/control_readings.h): said once a second at most.
void MissionTracker::onImplausibleReadings(uint64_t timeUs, int sensors)
{
    std::string names;
    for (unsigned i = 0; i < RONNY_IR_COUNT; ++i) {
        if (sensors & (1 << i))
            names += std::string(names.empty() ? "" : ", ") + ronny_ir_sensor_name(i);
    }
    addEvent(timeUs, EventKind::ImplausibleReadings, "implausible IR readings, not used: " + names);
}

// A unit's calibration read-back (0x39, 0x71; docs/protocol.md): the block
// blank or damaged (the unit runs on its defaults; said at power-on with
// field 0), or a write it refused or could not store. An ok read-back is
// no event: a request lists every field.
void MissionTracker::onCalibration(uint64_t timeUs, ronny_module unit, const CalibrationFields &fields)
{
    const std::string who = std::string(ronny_module_name(unit)) + " unit calibration";
    const std::string field = calibrationFieldName(unit, fields.field);
    const auto status = static_cast<ronny_calibration_status>(fields.status);
    if (status == RONNY_CALIBRATION_REJECTED || status == RONNY_CALIBRATION_WRITE_FAILED) {
        addEvent(timeUs, EventKind::Calibration,
                 who + ": " + field + (status == RONNY_CALIBRATION_REJECTED ? " rejected (out of range)" : " not stored (EEPROM)") +
                     ", in use " + std::to_string(fields.value));
    } else if (status != RONNY_CALIBRATION_OK && fields.field == RONNY_CALIBRATION_BLOCK_FIELD) {
        addEvent(timeUs, EventKind::Calibration,
                 who + " " + ronny_calibration_status_name(static_cast<unsigned>(status)) + ", using the defaults");
    }
}

void MissionTracker::noteSuspect(uint64_t timeUs, const std::string &reason)
{
    timeline_.addBurst(timeUs, EventKind::SuspectFrames, "suspect frame: " + reason);
}

void MissionTracker::noteLink(uint64_t timeUs, bool up, const std::string &why)
{
    addEvent(timeUs, up ? EventKind::LinkBack : EventKind::LinkSilent, why);
}

void MissionTracker::noteDamage(uint64_t timeUs, const std::string &description)
{
    timeline_.addBurst(timeUs, EventKind::Damage, description);
}

void MissionTracker::finish() { decideCrossings(true); }

void MissionTracker::clear() { *this = MissionTracker(); }

// ---- phases and missions -----------------------------------------------------

Mission *MissionTracker::running()
{
    if (missions_.empty() || missions_.back().ended())
        return nullptr;
    return &missions_.back();
}

void MissionTracker::changePhase(uint64_t timeUs, Phase phase, Square square, PhaseSource source)
{
    if (phase == phase_) {
        phaseSourceOfCurrent_ = source;
        return;
    }
    phase_ = phase;
    phaseSourceOfCurrent_ = source;
    addEvent(timeUs, EventKind::PhaseChange,
             std::string(phaseText(phase)) + (source == PhaseSource::Inferred ? " (inferred)" : ""), phase);
    Mission *mission = running();
    if (mission && !mission->phases.empty())
        mission->phases.back().endUs = timeUs;
    if (!mission && isRunning(phase)) {
        beginMission(timeUs, phase);
        mission = &missions_.back();
    }
    if (!mission)
        return;
    mission->phases.push_back({phase, source, timeUs, std::nullopt, square});
    enterPhase(*mission, timeUs, phase);
    if (!isRunning(phase))
        endMission(*mission, timeUs, phase);
}

void MissionTracker::beginMission(uint64_t timeUs, Phase phase)
{
    // Unfinished judge's instants of the previous mission stay as they are.
    decideCrossings(true);
    Mission mission;
    mission.firstSeenUs = timeUs;
    if (phase == Phase::ENTER_MAZE)
        mission.startUs = timeUs;
    mission.regulatorAtStart = regulator_;
    mission.regulator = regulator_;
    missions_.push_back(std::move(mission));
    if (missions_.size() > kMaxMissions) {
        missions_.pop_front();
        ++missionsDropped_;
    }
    mappingLine_.reset();
    rescueLine_.reset();
    mappingLegOver_ = false;
    lastStartSquareUs_.reset();
    addEvent(timeUs, EventKind::MissionStart,
             phase == Phase::ENTER_MAZE ? "mission started" : "mission under way (its start was not seen)");
}

void MissionTracker::enterPhase(Mission &mission, uint64_t timeUs, Phase phase)
{
    const Phase before = mission.phases.size() >= 2 ? mission.phases[mission.phases.size() - 2].phase : Phase::IDLE;
    if (before == Phase::GRAB_PACKAGE)
        mappingLegOver_ = true;
    switch (phase) {
    case Phase::GRAB_PACKAGE:
        // At the start square's centre, about to drive out across the line.
        mappingLine_.emplace(0.0);
        mappingLine_->anchor(timeUs);
        break;
    case Phase::NAVIGATE_TO_GOAL:
        if (before == Phase::GRAB_PACKAGE) {
            mission.pickedUpUs = timeUs;
            addEvent(timeUs, EventKind::SuppliesPickedUp, "supplies picked up");
        }
        mission.rescuePath.assign(1, kStartSquare);
        mission.rescuePathCut = false;
        break;
    case Phase::END:
        if (before == Phase::DROP_PACKAGE) {
            const Square at = mission.phases[mission.phases.size() - 2].square;
            mission.droppedUs = timeUs;
            mission.droppedAt = at;
            addEvent(timeUs, EventKind::SuppliesDropped,
                     mission.suppliesDelivered() ? "supplies left in the goal"
                                                 : "supplies left at " + squareText(at) + ", not the goal");
        }
        rescueLine_.emplace(kBodyRadiusMm);
        // The drop may end at the start square (a goal next to it).
        if (lastStartSquareUs_ && before == Phase::DROP_PACKAGE &&
            *lastStartSquareUs_ >= mission.phases[mission.phases.size() - 2].beginUs)
            rescueLine_->anchor(*lastStartSquareUs_);
        break;
    default:
        break;
    }
}

void MissionTracker::endMission(Mission &mission, uint64_t timeUs, Phase phase)
{
    mission.endedUs = timeUs;
    if (isAborted(phase)) {
        mission.abortedAs = phase;
        if (phase == Phase::ABORTED_COLLISION) {
            ++mission.collisions;
            addEvent(timeUs, EventKind::Collision, "stopped against a wall");
        }
    }
    decideCrossings(false);
    const MissionResult result = resultOf(mission);
    std::string text = "mission ";
    text += result == MissionResult::Running ? "ended" : resultName(result);
    if (isAborted(phase))
        text += std::string(" (") + phaseText(phase) + ")";
    addEvent(timeUs, EventKind::MissionEnd, text, phase);
}

// ---- what the robot reports along the way --------------------------------------

void MissionTracker::onPosition(uint64_t timeUs, Square square)
{
    position_ = square;
    if (square == kStartSquare) {
        lastStartSquareUs_ = timeUs;
        if (rescueLine_ && phase_ == Phase::END && !rescueLine_->tapeSeen())
            rescueLine_->anchor(timeUs);
    }
    Mission *mission = running();
    if (!mission || phase_ != Phase::NAVIGATE_TO_GOAL || square == kStartArea)
        return;
    std::vector<Square> &path = mission->rescuePath;
    if (!path.empty() && path.back() == square)
        return;
    if (path.size() >= kMaxPathSquares) {
        mission->rescuePathCut = true;
        return;
    }
    path.push_back(square);
}

void MissionTracker::onOdometry(uint64_t timeUs, int distanceMm, uint64_t longestRelayUs)
{
    odometer_.add(timeUs, distanceMm, longestRelayUs);
    if (Mission *mission = running())
        mission->distanceMm += std::abs(distanceMm);
}

void MissionTracker::onTape(uint64_t timeUs)
{
    if (phase_ == Phase::GRAB_PACKAGE && mappingLine_)
        mappingLine_->tape(timeUs);
    else if (phase_ == Phase::END && rescueLine_)
        rescueLine_->tape(timeUs);
}

void MissionTracker::onRegulator(const RegulatorSettings &settings)
{
    if (Mission *mission = running()) {
        if (mission->regulator && !(*mission->regulator == settings))
            ++mission->regulatorChanges;
        mission->regulator = settings;
        if (!mission->regulatorAtStart)
            mission->regulatorAtStart = settings;
    }
    regulator_ = settings;
}

void MissionTracker::decideCrossings(bool final)
{
    if (missions_.empty())
        return;
    Mission &mission = missions_.back();
    if (mappingLine_ && !mission.mappingEndUs) {
        if (auto at = mappingLine_->crossing(odometer_, final || mappingLegOver_)) {
            mission.mappingEndUs = at;
            if (auto seconds = mappingTimeS(mission))
                addEvent(*at, EventKind::StartLine, "start line crossed: mapping time " + secondsText(*seconds),
                         Phase::GRAB_PACKAGE);
        }
    }
    if (rescueLine_ && !mission.rescueEndUs && mission.mappingEndUs) {
        // At the latest when the robot reports it stopped in the start area.
        const std::optional<uint64_t> latest =
            mission.phase() == Phase::DONE ? mission.endedUs : std::optional<uint64_t>();
        if (auto at = rescueLine_->crossing(odometer_, final || mission.ended(), latest)) {
            mission.rescueEndUs = at;
            if (auto seconds = rescueTimeS(mission))
                addEvent(*at, EventKind::StartLine,
                         "start line fully crossed: rescue time " + secondsText(*seconds), Phase::END);
        }
    }
}

void MissionTracker::addEvent(uint64_t timeUs, EventKind kind, std::string text, Phase phase)
{
    TimelineEvent event;
    event.timeUs = timeUs;
    event.kind = kind;
    event.text = std::move(text);
    event.phase = phase;
    event.source = phaseSourceOfCurrent_;
    timeline_.add(std::move(event));
}

// ---- what it adds up to ---------------------------------------------------------

std::optional<double> MissionTracker::mappingTimeS(const Mission &mission) const
{
    if (!mission.startUs || !mission.mappingEndUs)
        return std::nullopt;
    return secondsBetween(*mission.startUs, *mission.mappingEndUs);
}

std::optional<double> MissionTracker::rescueTimeS(const Mission &mission) const
{
    if (!mission.mappingEndUs || !mission.rescueEndUs)
        return std::nullopt;
    return secondsBetween(*mission.mappingEndUs, *mission.rescueEndUs);
}

namespace {

// The rescue drive against the map: as short as the shortest known way, and
// whether an unexplored square could have made a shorter one.
struct PathVerdict {
    std::optional<bool> shortest;
    bool proven = false;
};

PathVerdict judgePath(const Mission &mission)
{
    PathVerdict verdict;
    if (!mission.droppedAt || !mission.goal || mission.rescuePath.empty() || mission.rescuePathCut)
        return verdict;
    const std::optional<int> known = mission.map.shortestKnownPath(kStartSquare, *mission.goal);
    const std::optional<int> possible = mission.map.shortestPossiblePath(kStartSquare, *mission.goal);
    const auto driven = static_cast<int>(mission.rescuePath.size());
    if (!known)
        return verdict;
    verdict.shortest = mission.rescuePath.back() == *mission.goal && driven <= *known;
    verdict.proven = *verdict.shortest && possible && *possible == *known;
    return verdict;
}

// The score if the mission ended at the status's time: its times so far
// (rescue 0 while mapping runs) through the competition's rules.
std::optional<double> scoreSoFar(const Mission &mission, const MissionStatus &status, ScoreInputs inputs)
{
    if (!mission.startUs)
        return std::nullopt;
    if (mission.ended())
        return status.score.totalS;
    inputs.mappingTimeS = status.mappingS.value_or(0.0);
    inputs.rescueTimeS = status.rescueS.value_or(0.0);
    return mission::scoreOf(inputs).totalS;
}

} // namespace

ScoreInputs MissionTracker::scoreInputsOf(const Mission &mission) const
{
    ScoreInputs inputs;
    inputs.mappingTimeS = mappingTimeS(mission);
    inputs.rescueTimeS = rescueTimeS(mission);
    inputs.wrongPath = judgePath(mission).shortest == false;
    inputs.manualCorrections = judge_.manualCorrections;
    inputs.packageOutsideGoalCm = judge_.packageOutsideGoalCm.value_or(0.0);
    inputs.pickedUpAutonomously = mission.pickedUpUs.has_value() && !judge_.packageLoadedByHand;
    return inputs;
}

Score MissionTracker::scoreOf(const Mission &mission) const { return mission::scoreOf(scoreInputsOf(mission)); }

MissionResult MissionTracker::resultOf(const Mission &mission) const
{
    const Score score = scoreOf(mission);
    if (score.completed)
        return MissionResult::Completed;
    if (score.overTime)
        return MissionResult::OverTime;
    if (mission.abortedAs)
        return MissionResult::Aborted;
    return mission.ended() ? MissionResult::Finished : MissionResult::Running;
}

MissionStatus MissionTracker::status(std::optional<uint64_t> nowUs) const
{
    MissionStatus status;
    status.phase = phase_;
    status.source = phaseSourceOfCurrent_;
    status.squaresDrivable = squaresDrivable_;
    const Mission *mission = currentMission();
    if (!mission)
        return status;
    const uint64_t now = nowUs.value_or(latestUs_.value_or(mission->firstSeenUs));
    status.hasMission = true;
    status.result = resultOf(*mission);
    status.score = scoreOf(*mission);
    status.squaresExplored = mission->map.squaresExplored();
    status.goalFound = mission->goal.has_value();
    status.suppliesPickedUp = mission->pickedUpUs.has_value();
    status.suppliesDelivered = mission->suppliesDelivered();
    const PathVerdict path = judgePath(*mission);
    status.shortestPath = path.shortest;
    status.shortestPathProven = path.proven;
    const bool open = !mission->ended();
    if (mission->startUs) {
        const uint64_t stop = mission->rescueEndUs.value_or(mission->endedUs.value_or(now));
        status.clockS = secondsBetween(*mission->startUs, std::min(stop, now));
        status.mappingRunning = open && !mission->mappingEndUs;
        status.mappingS = mappingTimeS(*mission);
        if (status.mappingRunning)
            status.mappingS = secondsBetween(*mission->startUs, now);
    }
    if (mission->mappingEndUs) {
        status.rescueRunning = open && !mission->rescueEndUs;
        status.rescueS = rescueTimeS(*mission);
        if (status.rescueRunning)
            status.rescueS = secondsBetween(*mission->mappingEndUs, now);
    }
    status.scoreSoFarS = scoreSoFar(*mission, status, scoreInputsOf(*mission));
    return status;
}

} // namespace ronny::mission
