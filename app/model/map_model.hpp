// The station's copy of the robot's map: what the control unit has reported
// (drivable squares, walls, the goal), the walls the station saw itself with
// the IR sensors in manual mode, where the robot is (the pose estimate,
// pose::PoseEstimator: the one place that works it out) and the path it
// took, and the sliding view window, which always shows the robot.
#ifndef RONNY_MODEL_MAP_MODEL_HPP
#define RONNY_MODEL_MAP_MODEL_HPP

#include <QObject>
#include <QPoint>
#include <array>
#include <optional>

#include "model/map_window.hpp"
#include "pose/pose_estimator.hpp"
#include "pose/pose_track.hpp"
#include "pose/seen_walls.hpp"
#include "protocol/ronny_protocol.h"

namespace ronny::model {

enum class CellState { Unexplored, Drivable, Wall };

class MapModel : public QObject {
    Q_OBJECT
public:
    static constexpr int kSize = MapWindow::kMapSize;

    explicit MapModel(QObject *parent = nullptr);

    static bool inMap(QPoint cell);

    CellState cell(QPoint cell) const;
    // A wall the station saw with the IR sensors and the robot has not
    // reported (drawn in a colour of its own).
    bool seenWall(QPoint cell) const;
    int seenWallCount() const { return seen_.count(); }
    std::optional<QPoint> goal() const { return goal_; }
    // The robot's estimated pose; empty before the first position, odometry
    // or mode report of a session.
    const std::optional<pose::Pose> &pose() const { return estimator_.pose(); }
    const pose::PoseEstimator &estimator() const { return estimator_; }
    // The square the pose lies in (the marker's square).
    std::optional<QPoint> robot() const;
    // The path driven, in runs never joined to each other (pose_track.hpp).
    const pose::PoseTrack &path() const { return path_; }
    const MapWindow &window() const { return window_; }
    // Counts the changes of the squares and the window, not of the pose or
    // the path: a view that sees it unchanged after changed() knows only the
    // robot moved on.
    quint64 dataRevision() const { return revision_; }
    // Counts of squares by kind, for tests and the status line.
    int count(CellState state) const;

    // What the robot sent at session time `seconds`, as it concerns the map:
    // mapped squares, walls, the goal, and what the pose estimate takes
    // (positions, odometry, modes). Its verdict: why the message is
    // impossible when it is (then it changed nothing).
    pose::PoseEstimator::Verdict apply(const ronny::Message &message, double seconds);
    // IR distances (0xB0 / 0x40) seen from the estimated pose: in manual
    // mode, where the robot maps nothing itself, the station maps the walls.
    void seeWithIr(const std::array<uint16_t, RONNY_IR_COUNT> &mm);
    // Speeds checked by the pose estimate (for links over a wire; off by default).
    void setSpeedChecked(bool checked) { estimator_.setSpeedChecked(checked); }

    // The message handlers of the tests and benches: false when the square
    // is outside the 33 x 33 map (the model must not trust its callers).
    bool markDrivable(QPoint cell);
    bool markWall(QPoint cell);
    bool markGoal(QPoint cell);
    // A position report, and odometry (the 2015 robot's when rotationDeg is
    // empty), at the session time of the last message.
    bool moveRobot(QPoint cell);
    void addOdometry(int distanceMm, std::optional<int> rotationDeg);

    // Between beginBatch() and endBatch() changes emit changed() once, at
    // the end: a batch of decoded messages repaints the map once.
    void beginBatch();
    void endBatch();

    // Reset map: forget the squares, the goal, the seen walls and the path
    // and centre the window again. The robot's pose is not map data: it
    // stays, and the path starts again where it is.
    void reset();
    // A new session: the pose is not known any more (a new robot, a reset
    // one); the squares and the path stay when `keepMap`, the old path never
    // joined to the new one.
    void startSession(bool keepMap);
    // Forget everything, the pose too: the state before the first message
    // (a replay rewinding to its start).
    void clear();

signals:
    // Emitted by every call that changed something; views repaint lazily.
    void changed();

private:
    bool setCell(QPoint cell, CellState state);
    void notifyChanged();
    void noteData(QPoint cell);
    void noteDataChanged();
    void followPose();
    // Keeps the robot's square in the window.
    void keepRobotInView();

    std::array<CellState, kSize * kSize> cells_{};
    std::optional<QPoint> goal_;
    pose::PoseEstimator estimator_;
    pose::PoseTrack path_;
    pose::SeenWalls seen_;
    MapWindow window_;
    double lastSeconds_ = 0.0;
    int batchDepth_ = 0;
    bool changedInBatch_ = false;
    quint64 revision_ = 0;
};

} // namespace ronny::model

#endif
