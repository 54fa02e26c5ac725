// The robot's map coordinates for a maze file's squares. The control unit's
// map (33 x 33, 2015 system section 5) puts the entrance square at (16,16) with
// the robot facing "north" into the maze; x is the row and north decreases
// it, east (to the robot's right at the start) increases y. A maze file may
// have its start area on any edge, so the file's grid is turned so that
// "north" is the direction from the start area to the entrance.
#ifndef RONNY_SIM_ROBOT_FRAME_HPP
#define RONNY_SIM_ROBOT_FRAME_HPP

#include <optional>

#include "sim/maze.hpp"
#include "sim/plane.hpp"

namespace ronny::sim {

struct MapCoordinate {
    int x = 0;
    int y = 0;
    bool operator==(const MapCoordinate &o) const { return x == o.x && y == o.y; }
    bool operator<(const MapCoordinate &o) const { return x != o.x ? x < o.x : y < o.y; }
};

constexpr int kMapSize = 33;
constexpr MapCoordinate kMapStart = {16, 16};

// A pose in the robot's map frame, continuous: millimetres along the map's x
// (the row; north decreases it) and y (the column; east increases it), with
// the centre of map square (x, y) at (400 x, 400 y); the heading in degrees
// counter-clockwise from the map's north (as the odometry's rotation counts),
// in [0, 360). The station's pose estimate uses the same frame.
struct MapPose {
    double xMm = 0.0;
    double yMm = 0.0;
    double headingDeg = 0.0;
};

class RobotFrame {
public:
    // Throws std::invalid_argument when the maze has no single start area
    // with a single entrance.
    explicit RobotFrame(const Maze &maze);

    MapCoordinate toMap(Square square) const;
    Square toSquare(MapCoordinate coordinate) const;
    // Where a pose of the world (plane.hpp) is on the robot's map: the
    // simulator's true pose as the station's estimate would put it.
    MapPose toMapPose(const Pose &pose) const;
    // The file direction the robot calls north.
    GridDirection north() const { return north_; }

private:
    Square entrance_;
    GridDirection north_;
    int northRow_, northCol_; // unit step of "north" on the file's grid
};

} // namespace ronny::sim

#endif
