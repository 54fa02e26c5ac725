// All models of the station together, and the one place where decoded
// events change them. Live links and replays feed the same function with the
// same timed events, so a replay looks exactly like the live session by
// construction.
#ifndef RONNY_MODEL_STATION_MODELS_HPP
#define RONNY_MODEL_STATION_MODELS_HPP

#include <QObject>
#include <vector>

#include "model/link_health.hpp"
#include "model/link_stats.hpp"
#include "model/map_model.hpp"
#include "model/mission_model.hpp"
#include "model/plausibility_check.hpp"
#include "model/protocol_log.hpp"
#include "model/regulator_tuning.hpp"
#include "model/robot_state.hpp"
#include "model/sensor_history.hpp"
#include "model/test_run_score.hpp"
#include "recording/timed_event.hpp"

namespace ronny::model {

class StationModels : public QObject {
    Q_OBJECT
public:
    explicit StationModels(QObject *parent = nullptr);

    MapModel &map() { return map_; }
    const MapModel &map() const { return map_; }
    RobotState &robot() { return robot_; }
    const RobotState &robot() const { return robot_; }
    LinkHealth &health() { return health_; }
    const LinkHealth &health() const { return health_; }
    LinkStats &stats() { return stats_; }
    const LinkStats &stats() const { return stats_; }
    SensorHistory &history() { return history_; }
    const SensorHistory &history() const { return history_; }
    RegulatorTuning &tuning() { return tuning_; }
    const RegulatorTuning &tuning() const { return tuning_; }
    ProtocolLog &log() { return log_; }
    const ProtocolLog &log() const { return log_; }
    // The regulator's error on each straight (runscore), of what the robot sent.
    const TestRunScore &testRun() const { return testRun_; }
    MissionModel &mission() { return mission_; }
    const MissionModel &mission() const { return mission_; }

    // Applies decoded events in order. Every event of either direction goes
    // into the protocol log; what the robot sent changes the map, the robot
    // state and the sensor history, and its decoder errors are counted by
    // kind. Suspect frames (PlausibilityCheck, and what the pose estimate
    // refuses: pose_estimator.hpp) change nothing but the log,
    // which marks them, and the suspect count. Each model signals one change per call. Messages the PC itself
    // sends (drive commands echoed back by a loop-back cable, say) change
    // nothing but the log.
    void apply(std::vector<recording::TimedEvent> events);
    // Whether received frames are checked for readings no robot can produce
    // (the default). Only bytes that crossed a wire need it: the in-process
    // simulated robot loses no byte, and it may run faster than real time,
    // which would make real speeds look impossible.
    // The pose estimate's speed checks follow it.
    void setPlausibilityChecked(bool checked);

    // Every model back to its state before the first message (not the
    // link statistics, which count traffic, not content).
    void clear();
    // A new link's session begins: every model and the statistics start
    // empty; the map too unless `keepMap`.
    void startSession(bool keepMap);

private:
    void clearAllButTheMap();
    // Applies what the robot sent; returns why the frame is suspect (and
    // applies nothing) when it is.
    QString applyReceived(const recording::TimedEvent &event);
    void applyMessage(const ronny::Message &message);
    void applyDistances(const RobotState::Distances &mm);

    MapModel map_;
    RobotState robot_;
    LinkHealth health_;
    LinkStats stats_;
    SensorHistory history_;
    ProtocolLog log_;
    PlausibilityCheck plausibility_;
    RegulatorTuning tuning_;
    TestRunScore testRun_;
    MissionModel mission_;
    bool plausibilityChecked_ = true;
};

} // namespace ronny::model

#endif
