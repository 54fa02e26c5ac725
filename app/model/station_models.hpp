// All models of the station together, and the one place where decoded
// messages change them. Live links and replays feed the same function, so a
// replay looks exactly like the live session by construction.
#ifndef RONNY_MODEL_STATION_MODELS_HPP
#define RONNY_MODEL_STATION_MODELS_HPP

#include <QObject>
#include <vector>

#include "model/link_stats.hpp"
#include "model/map_model.hpp"
#include "model/robot_state.hpp"
#include "protocol/ronny_message.hpp"

namespace ronny::model {

class StationModels : public QObject {
    Q_OBJECT
public:
    explicit StationModels(QObject *parent = nullptr);

    MapModel &map() { return map_; }
    const MapModel &map() const { return map_; }
    RobotState &robot() { return robot_; }
    const RobotState &robot() const { return robot_; }
    LinkStats &stats() { return stats_; }
    const LinkStats &stats() const { return stats_; }

    // Applies decoded events in order: messages change the map and robot
    // state, errors are counted by kind. Each model signals one change per
    // call. Messages the PC itself sends (drive
    // commands echoed back by a loop-back cable, say) change nothing.
    void apply(const std::vector<ronny::Event> &events);
    void apply(const ronny::Event &event);
    // Every model back to its state before the first message (not the
    // link statistics, which count traffic, not content).
    void clear();

private:
    void applyMessage(const ronny::Message &message);

    MapModel map_;
    RobotState robot_;
    LinkStats stats_;
};

} // namespace ronny::model

#endif
