// What the station knows about the robot apart from its map: the last IR
// distances, the distance driven (summed from odometry), the tape sensor and
// the mode the control unit reports.
#ifndef RONNY_MODEL_ROBOT_STATE_HPP
#define RONNY_MODEL_ROBOT_STATE_HPP

#include <QObject>
#include <array>
#include <cstdint>
#include <optional>

#include "protocol/ronny_protocol.h"

namespace ronny::model {

enum class RobotMode { Unknown, Autonomous, Manual };

const char *robotModeName(RobotMode mode);

class RobotState : public QObject {
    Q_OBJECT
public:
    using Distances = std::array<uint16_t, RONNY_IR_COUNT>;
    // The communication unit's bus counters (0xB1, once a second), counted
    // since it started.
    struct BusHealth {
        int arbitrationLost = 0;
        int retries = 0;
        int droppedFrames = 0;
        int uartOverruns = 0;
    };

    explicit RobotState(QObject *parent = nullptr);

    RobotMode mode() const { return mode_; }
    // Empty until the first sensor message.
    std::optional<Distances> distances() const { return distances_; }
    // Sum of the distance_mm of every odometry message (signed: reversing
    // counts back).
    qint64 totalDistanceMm() const { return totalDistanceMm_; }
    // Everything driven, forwards and backwards alike: never decreases.
    qint64 odometerMm() const { return odometerMm_; }
    qint64 totalRotationDeg() const { return totalRotationDeg_; }
    int tapeFoundCount() const { return tapeFoundCount_; }
    std::optional<int> tapeReference() const { return tapeReference_; }
    // 'F' 'E' 'L' reports of the 2015 communication unit: bus headers it did
    // not know.
    int busErrorReports() const { return busErrorReports_; }
    std::optional<int> lastUnknownBusHeader() const { return lastUnknownBusHeader_; }
    // Empty until the first 0xB1 (the 2015 robot sends none).
    std::optional<BusHealth> busHealth() const { return busHealth_; }

    void setMode(RobotMode mode);
    void setDistances(const Distances &distances);
    void addOdometry(int distanceMm, int rotationDeg);
    void noteTapeFound();
    void setTapeReference(int value);
    void noteBusErrorReport(int busHeader);
    void setBusHealth(const BusHealth &health);

    // Between beginBatch() and endBatch() changed() is emitted once, at the
    // end (odometry arrives at up to 1 kHz; the panel needs one refresh).
    void beginBatch();
    void endBatch();

    // Back to the state before the first message (a replay rewinding).
    void clear();

signals:
    void modeChanged(ronny::model::RobotMode mode);
    void changed();

private:
    void notifyChanged();

    int batchDepth_ = 0;
    bool changedInBatch_ = false;
    RobotMode mode_ = RobotMode::Unknown;
    std::optional<Distances> distances_;
    qint64 totalDistanceMm_ = 0;
    qint64 totalRotationDeg_ = 0;
    qint64 odometerMm_ = 0;
    std::optional<BusHealth> busHealth_;
    int tapeFoundCount_ = 0;
    std::optional<int> tapeReference_;
    int busErrorReports_ = 0;
    std::optional<int> lastUnknownBusHeader_;
};

} // namespace ronny::model

#endif
