// The station's copy of the robot's map: what the control unit has reported
// (drivable squares, walls, the goal, the robot's positions), the path it has
// driven, its heading from the last move, the pose dead-reckoned from
// odometry between positions, and the sliding view window.
#ifndef RONNY_MODEL_MAP_MODEL_HPP
#define RONNY_MODEL_MAP_MODEL_HPP

#include <QObject>
#include <QPoint>
#include <QVector>
#include <array>
#include <optional>

#include "model/map_window.hpp"
#include "model/pose_estimate.hpp"

namespace ronny::model {

enum class CellState { Unexplored, Drivable, Wall };

// Compass heading of the robot; the robot starts facing north (towards
// decreasing x, the row index).
enum class Heading { North, East, South, West };

const char *headingName(Heading heading);
// The compass heading in degrees counter-clockwise from north (east is 270).
double headingDegrees(Heading heading);

class MapModel : public QObject {
    Q_OBJECT
public:
    static constexpr int kSize = MapWindow::kMapSize;

    explicit MapModel(QObject *parent = nullptr);

    static bool inMap(QPoint cell);

    CellState cell(QPoint cell) const;
    std::optional<QPoint> goal() const { return goal_; }
    std::optional<QPoint> robot() const { return robot_; }
    Heading heading() const { return heading_; }
    // The robot's estimated pose: the last position, moved on by the odometry
    // received since. Empty before the first position or odometry message.
    std::optional<MapPose> pose() const { return estimate_.pose(); }
    // Every distinct position in order of arrival (repeats of the same square
    // in a row are kept once).
    const QVector<QPoint> &path() const { return path_; }
    const MapWindow &window() const { return window_; }
    // Counts the changes of everything but the pose estimate: a view that
    // sees it unchanged after changed() knows only the robot moved on.
    quint64 dataRevision() const { return revision_; }
    // Counts of squares by kind, for tests and the status line.
    int count(CellState state) const;

    // The message handlers. Coordinates outside 0..32 are refused (false) and
    // change nothing; the decoder never delivers them, but a model must not
    // trust its callers.
    bool markDrivable(QPoint cell);
    bool markWall(QPoint cell);
    bool markGoal(QPoint cell);
    bool moveRobot(QPoint cell);
    // Odometry (0x41); the 2015 dialect's carries no rotation, and then the
    // pose's heading is the last move's.
    void addOdometry(int distanceMm, std::optional<int> rotationDeg);

    // Between beginBatch() and endBatch() changes emit changed() once, at
    // the end: a batch of decoded messages repaints the map once.
    void beginBatch();
    void endBatch();

    // Reset map: forget the squares, the goal and the path and centre the
    // window again. The robot's position is not map data: it stays, so the
    // robot does not vanish until its next position message.
    void reset();
    // Forget everything, the robot's position and heading too: the state
    // before the first message (a replay rewinding to its start).
    void clear();

signals:
    // Emitted by every call that changed something; views repaint lazily.
    void changed();

private:
    bool setCell(QPoint cell, CellState state);
    void notifyChanged();
    void noteData(QPoint cell);
    void noteDataChanged();

    std::array<CellState, kSize * kSize> cells_{};
    std::optional<QPoint> goal_;
    std::optional<QPoint> robot_;
    Heading heading_ = Heading::North;
    PoseEstimate estimate_;
    bool odometryTurns_ = false; // rotation received: the estimate's heading is the odometry's
    QVector<QPoint> path_;
    MapWindow window_;
    int batchDepth_ = 0;
    bool changedInBatch_ = false;
    quint64 revision_ = 0;
};

} // namespace ronny::model

#endif
