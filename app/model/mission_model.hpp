// The mission for the station's panels: ronny::mission's MissionTracker
// (app/mission, docs/mission.md), fed by StationModels::apply like every
// other model, so a live link, the simulator, `ronny emu` and a replay show
// the same. It draws nothing; the mission strip, the event timeline, the
// replay bar's marks and the mission report read it:
//
//   status(nowUs)   the strip: phase in words and whether reported or
//                   inferred, the mission clock, mapping and rescue time
//                   (running or final), the score, squares explored (of the
//                   maze's drivable ones when known), goal found, supplies
//                   picked up / delivered. Without a time: as of the latest
//                   event (a replay's position; live, at most a sensor
//                   period behind).
//   timeline()      the events with their session times (mission start,
//                   phases, goal, supplies, start line, modes, link silent
//                   and back, collisions, suspect frames, decoder errors).
//   tracker()       the rest: every mission of the session with its phases,
//                   map and rescue path, for the report.
//   setJudgeInputs  what the judge at the track counted (manual
//                   corrections, the package's distance from the goal, a
//                   package loaded by hand); the score follows.
//
// changed() comes once per batch that changed anything and after clear();
// timelineChanged() when the timeline gained or lost events; missionEnded()
// once when the current mission reached done or aborted (the moment to save
// its report beside the recording).
#ifndef RONNY_MODEL_MISSION_MODEL_HPP
#define RONNY_MODEL_MISSION_MODEL_HPP

#include <QObject>
#include <QString>
#include <optional>
#include <utility>
#include <vector>

#include "mission/mission_tracker.hpp"
#include "recording/timed_event.hpp"

namespace ronny::model {

class MissionModel : public QObject {
    Q_OBJECT
public:
    explicit MissionModel(QObject *parent = nullptr);

    mission::MissionStatus status(std::optional<uint64_t> nowUs = std::nullopt) const
    {
        return tracker_.status(nowUs);
    }
    const mission::Timeline &timeline() const { return tracker_.timeline(); }
    const mission::MissionTracker &tracker() const { return tracker_; }

    // A batch of events in session order; `suspect` names the ones the
    // plausibility check refused (index, reason): they go to the timeline
    // only.
    void apply(const std::vector<recording::TimedEvent> &events,
               const std::vector<std::pair<std::size_t, QString>> &suspect = {});
    // The live link failed or vanished (at the latest event's time).
    void noteLinkLost(const QString &why);
    void setJudgeInputs(const mission::JudgeInputs &inputs);
    // The maze's drivable squares, when the station knows the maze (the
    // simulator's); empty for a real robot.
    void setSquaresDrivable(std::optional<int> squares);
    // Back to before the first event (a replay's rewind): the judge's
    // inputs and the maze stay, they belong to the session.
    void clear();
    // A new session: nothing stays.
    void startSession();

signals:
    void changed();
    void timelineChanged();
    void missionEnded();

private:
    void signalChanges(std::size_t eventsBefore);
    void forgetEvents();

    mission::MissionTracker tracker_;
    // The end of the mission missionEnded() was last emitted for.
    std::optional<uint64_t> signalledEndUs_;
};

} // namespace ronny::model

#endif
