// The mission report of a recording: what `ronny report FILE --json` prints
// and what the station's one-page report (PNG, PDF) draws, built once from
// the tracker that followed the recording (recording_follow.hpp). It
// describes the recording's last mission (a recording may hold several:
// missionCount says how many), the recording itself (program, link,
// damage) and the session's timeline.
//
// Drawing it is not done here: a renderer takes a Report (the map, the
// rescue path and the phases are in `mission`, the events in `events`)
// and needs nothing else.
#ifndef RONNY_MISSION_REPORT_HPP
#define RONNY_MISSION_REPORT_HPP

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "mission/mission_tracker.hpp"
#include "mission/recording_follow.hpp"
#include "runscore/run_scorer.hpp"

namespace ronny::mission {

struct Report {
    // The recording.
    std::string file;
    std::string stationVersion;   // the program that recorded it (header app_version)
    std::string reportVersion;    // the program that made the report
    std::string link;             // serial, simulator, emulator
    std::string startTime;        // wall clock, UTC
    ronny_dialect dialect = RONNY_DIALECT_STANDARD;
    // The robot reports no firmware version; the simulator and the emulator
    // run this project's firmware of the recording program's version.
    std::optional<std::string> firmwareVersion;
    std::vector<recording::Damage> damage;
    uint64_t damageCount = 0;
    bool readFailed = false;
    std::optional<double> lengthS;

    // The recording's last mission, if any.
    std::size_t missionCount = 0;
    std::optional<Mission> mission;
    MissionResult result = MissionResult::Running;
    MissionStatus status;           // as of the end of the recording
    std::optional<double> mappingTimeS; // the judge's, once it ended (not a running clock)
    std::optional<double> rescueTimeS;
    PhaseSource phaseSource = PhaseSource::Inferred;

    // The whole recording.
    std::vector<TimelineEvent> events;
    std::size_t eventsDropped = 0;
    int suspectFrames = 0;
    int decoderErrors = 0;
    int linkSilences = 0;
    // The scored test run of the whole recording (runscore): the
    // wall-following error the regulator saw over its straights, in total
    // and per regulator setting in force.
    runscore::ErrorStatistics wallFollowing;
    std::vector<std::pair<runscore::RegulatorGains, runscore::ErrorStatistics>> wallFollowingByGains;

    // "completed", "incomplete" (the recording ends during the mission),
    // "aborted", "over_time", "finished", "no mission".
    std::string outcome() const;
};

// `scorer` followed the same events as `tracker` (followRecording's
// observer) and was finished.
Report buildReport(const MissionTracker &tracker, const runscore::RunScorer &scorer, const FollowedRecording &followed,
                   const std::string &file, const std::string &reportVersion);

// One JSON object (docs/mission.md, "ronny report" lists the keys).
std::string reportJson(const Report &report);
// A few lines for people.
std::string reportText(const Report &report);

} // namespace ronny::mission

#endif
