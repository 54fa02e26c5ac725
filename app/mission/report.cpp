#include "mission/report.hpp"

#include <cmath>
#include <cstdio>
#include <sstream>

#include <nlohmann/json.hpp>

#include "recording/wall_clock.hpp"
#include "runscore/score_text.hpp"

namespace ronny::mission {

namespace {

using Json = nlohmann::ordered_json;

// Times to the millisecond, as `ronny mission --json` gives them.
double roundedS(double seconds) { return std::round(seconds * 1000.0) / 1000.0; }
double secondsOf(uint64_t timeUs) { return roundedS(static_cast<double>(timeUs) / 1e6); }

Json optionalSeconds(const std::optional<double> &seconds)
{
    return seconds ? Json(roundedS(*seconds)) : Json(nullptr);
}

Json squareJson(const std::optional<Square> &square)
{
    if (!square)
        return nullptr;
    return Json{{"x", square->x}, {"y", square->y}};
}

Json regulatorJson(const std::optional<RegulatorSettings> &settings)
{
    if (!settings)
        return nullptr;
    return Json{{"kp", settings->kpByte * RONNY_GAIN_UNIT}, {"kd", settings->kdByte * RONNY_GAIN_UNIT},
                {"trim", settings->trim}};
}

Json phasesJson(const Mission &mission)
{
    Json phases = Json::array();
    for (const PhaseSpan &span : mission.phases) {
        phases.push_back({{"phase", phaseName(span.phase)},
                          {"source", sourceName(span.source)},
                          {"start_s", secondsOf(span.beginUs)},
                          {"end_s", span.endUs ? Json(secondsOf(*span.endUs)) : Json(nullptr)},
                          {"x", span.square.x},
                          {"y", span.square.y}});
    }
    return phases;
}

Json eventsJson(const std::vector<TimelineEvent> &events)
{
    Json out = Json::array();
    for (const TimelineEvent &event : events) {
        Json item{{"t", secondsOf(event.timeUs)}, {"kind", eventKindName(event.kind)}, {"text", event.text}};
        if (event.count > 1)
            item["count"] = event.count;
        out.push_back(std::move(item));
    }
    return out;
}

Json damageJson(const std::vector<recording::Damage> &damage)
{
    Json out = Json::array();
    for (const recording::Damage &d : damage)
        out.push_back({{"offset", d.offset}, {"length", d.length}, {"reason", d.reason}});
    return out;
}

Json errorJson(const runscore::ErrorStatistics &error)
{
    return Json{{"straights", error.stretches()},
                {"length_m", roundedS(error.lengthMm() / 1000.0)},
                {"samples", error.samples()},
                {"rms_mm", std::round(error.rmsMm() * 10.0) / 10.0},
                {"peak_mm", error.peakMm()},
                {"zero_crossings_per_m", std::round(error.crossingsPerMetre() * 100.0) / 100.0}};
}

// null when no straight was scored (a manual session, a robot that never
// drove a straight).
Json wallFollowingJson(const Report &r)
{
    if (r.wallFollowing.samples() == 0)
        return nullptr;
    Json json = errorJson(r.wallFollowing);
    Json byRegulator = Json::array();
    for (const auto &[gains, error] : r.wallFollowingByGains) {
        Json item{{"kp", gains.kp}, {"kd", gains.kd}, {"trim", gains.trim}};
        item.update(errorJson(error));
        byRegulator.push_back(std::move(item));
    }
    json["by_regulator"] = std::move(byRegulator);
    return json;
}

int countOf(const std::vector<TimelineEvent> &events, EventKind kind)
{
    int count = 0;
    for (const TimelineEvent &event : events)
        count += event.kind == kind ? event.count : 0;
    return count;
}

} // namespace

std::string Report::outcome() const
{
    if (!mission)
        return "no mission";
    if (result == MissionResult::Running)
        return "incomplete";
    return resultName(result);
}

Report buildReport(const MissionTracker &tracker, const runscore::RunScorer &scorer, const FollowedRecording &followed,
                   const std::string &file, const std::string &reportVersion)
{
    Report report;
    report.file = file;
    report.reportVersion = reportVersion;
    report.dialect = followed.dialect;
    if (followed.header) {
        report.stationVersion = followed.header->appVersion;
        report.link = followed.header->link;
        report.startTime = recording::formatUtc(followed.header->startUnixUs);
        if (report.link == "simulator" || report.link == "emulator")
            report.firmwareVersion = followed.header->appVersion;
    }
    report.damage = followed.damage;
    report.damageCount = followed.damageCount;
    report.readFailed = followed.readFailed;
    if (followed.lengthUs)
        report.lengthS = static_cast<double>(*followed.lengthUs) / 1e6;
    report.missionCount = tracker.missions().size();
    if (const Mission *mission = tracker.currentMission()) {
        report.mission = *mission;
        report.result = tracker.resultOf(*mission);
        report.mappingTimeS = tracker.mappingTimeS(*mission);
        report.rescueTimeS = tracker.rescueTimeS(*mission);
    }
    report.status = tracker.status();
    report.phaseSource = tracker.phaseSource();
    const auto &events = tracker.timeline().events();
    report.events.assign(events.begin(), events.end());
    report.eventsDropped = tracker.timeline().dropped();
    report.suspectFrames = countOf(report.events, EventKind::SuspectFrames);
    report.decoderErrors = countOf(report.events, EventKind::DecoderErrors);
    report.linkSilences = countOf(report.events, EventKind::LinkSilent);
    report.wallFollowing = scorer.total();
    report.wallFollowingByGains = scorer.byGains();
    return report;
}

std::string reportJson(const Report &r)
{
    const MissionStatus &s = r.status;
    Json json;
    json["file"] = r.file;
    json["result"] = r.outcome();
    json["completed"] = r.result == MissionResult::Completed;
    json["phase_source"] = sourceName(r.phaseSource);
    json["mapping_time_s"] = optionalSeconds(r.mappingTimeS);
    json["rescue_time_s"] = optionalSeconds(r.rescueTimeS);
    json["total_time_s"] = roundedS(s.score.totalS);
    json["mission_time_s"] = optionalSeconds(s.clockS);
    json["penalties_s"] = roundedS(s.score.penaltiesS);
    json["bonus_s"] = roundedS(s.score.bonusS);
    json["phases"] = r.mission ? phasesJson(*r.mission) : Json::array();
    json["collisions"] = r.mission ? r.mission->collisions : 0;
    json["package_in_goal"] = s.suppliesDelivered;
    json["package_picked_up"] = s.suppliesPickedUp;
    json["goal_found"] = s.goalFound;
    json["goal"] = r.mission ? squareJson(r.mission->goal) : Json(nullptr);
    json["shortest_path"] = s.shortestPath ? Json(*s.shortestPath) : Json(nullptr);
    json["shortest_path_proven"] = s.shortestPathProven;
    json["rescue_path_squares"] = r.mission ? static_cast<int>(r.mission->rescuePath.size()) : 0;
    json["squares_explored"] = s.squaresExplored;
    json["squares_drivable"] = s.squaresDrivable ? Json(*s.squaresDrivable) : Json(nullptr);
    json["distance_mm"] = r.mission ? static_cast<long long>(std::llround(r.mission->distanceMm)) : 0;
    json["regulator"] = r.mission ? regulatorJson(r.mission->regulator) : Json(nullptr);
    json["regulator_at_start"] = r.mission ? regulatorJson(r.mission->regulatorAtStart) : Json(nullptr);
    json["regulator_changes"] = r.mission ? r.mission->regulatorChanges : 0;
    json["wall_following"] = wallFollowingJson(r);
    json["missions"] = r.missionCount;
    json["station_version"] = r.stationVersion;
    json["report_version"] = r.reportVersion;
    json["firmware_version"] = r.firmwareVersion ? Json(*r.firmwareVersion) : Json(nullptr);
    json["link"] = r.link;
    json["dialect"] = r.dialect == RONNY_DIALECT_2015 ? "2015" : "standard";
    json["start_time"] = r.startTime;
    json["recording_length_s"] = optionalSeconds(r.lengthS);
    json["suspect_frames"] = r.suspectFrames;
    json["decoder_errors"] = r.decoderErrors;
    json["link_silences"] = r.linkSilences;
    json["damage"] = damageJson(r.damage);
    json["damage_count"] = r.damageCount;
    json["read_failed"] = r.readFailed;
    json["events"] = eventsJson(r.events);
    json["events_dropped"] = r.eventsDropped;
    return json.dump();
}

namespace {

std::string reportSecondsText(const std::optional<double> &seconds)
{
    if (!seconds)
        return "-";
    char text[32];
    std::snprintf(text, sizeof text, "%.1f s", *seconds);
    return text;
}

} // namespace

std::string reportText(const Report &r)
{
    const MissionStatus &s = r.status;
    std::ostringstream text;
    text << "result:           " << r.outcome();
    if (r.mission)
        text << " (" << r.missionCount << (r.missionCount == 1 ? " mission" : " missions")
             << " in the recording; the last one)";
    text << '\n';
    if (r.mission) {
        text << "phase:            " << phaseText(s.phase) << " (" << sourceName(r.phaseSource) << ")\n"
             << "mapping time:     " << reportSecondsText(r.mappingTimeS) << '\n'
             << "rescue time:      " << reportSecondsText(r.rescueTimeS) << '\n';
        char total[96];
        std::snprintf(total, sizeof total, "%.1f s (mapping + 3 x rescue + %.0f s penalties - %.0f s bonus)",
                      s.score.totalS, s.score.penaltiesS, s.score.bonusS);
        text << "total time:       " << (s.score.completed ? total : "900.0 s (not finished within 5 minutes)")
             << '\n'
             << "goal found:       " << (s.goalFound ? "yes" : "no") << '\n'
             << "supplies:         " << (s.suppliesDelivered ? "left in the goal" : s.suppliesPickedUp ? "picked up, not delivered" : "not picked up") << '\n'
             << "collisions:       " << r.mission->collisions << '\n'
             << "squares explored: " << s.squaresExplored << '\n'
             << "distance driven:  " << std::llround(r.mission->distanceMm) << " mm\n";
        for (const PhaseSpan &span : r.mission->phases) {
            char line[128];
            std::snprintf(line, sizeof line, "  %8.2f s  %s%s\n", static_cast<double>(span.beginUs) / 1e6,
                          phaseText(span.phase), span.source == PhaseSource::Inferred ? " (inferred)" : "");
            text << line;
        }
    }
    text << "wall following:   " << runscore::describeRun(r.wallFollowing) << '\n';
    for (const auto &[gains, error] : r.wallFollowingByGains)
        text << "  " << runscore::describe(gains) << ": " << runscore::describeRun(error) << '\n';
    for (const recording::Damage &d : r.damage)
        text << "damage:           " << recording::describe(d) << '\n';
    if (r.damageCount > r.damage.size())
        text << "damage:           " << (r.damageCount - r.damage.size()) << " more stretches\n";
    return text.str();
}

} // namespace ronny::mission
