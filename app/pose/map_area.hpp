// Where on the robot's map the robot can be. The control unit's map puts the
// entrance square at (16,16) with the start area south of it at (17,16); the
// start area lies on the edge of the maze file's grid, so nothing lies south
// of its row, and a maze's squares (the start area aside) fit in 15 x 15
// (docs/maze-format.md, rules 2 and 3). So every square the robot can drive
// on lies in rows 2..17 and columns 2..30. A pose anywhere else is
// impossible, whatever the robot sent.
#ifndef RONNY_POSE_MAP_AREA_HPP
#define RONNY_POSE_MAP_AREA_HPP

#include "pose/pose.hpp"
#include "sim/maze.hpp"
#include "sim/maze_check.hpp"
#include "sim/robot_frame.hpp"

namespace ronny::pose {

constexpr double kSquareMm = sim::kSquareMm;
constexpr int kMapSize = sim::kMapSize;
constexpr MapSquare kStartSquare{sim::kMapStart.x, sim::kMapStart.y};
// The start area: the square south of the start square, where every run begins.
constexpr MapSquare kStartArea{kStartSquare.x + 1, kStartSquare.y};
// How far from the start square a maze's square can be, in squares.
constexpr int kMazeReach = sim::kMaxMazeSquares - 1;

// The square a point of the map frame (pose.hpp) lies in.
MapSquare squareAt(double xMm, double yMm);
// A square's centre in the map frame, in millimetres.
inline double centreMm(int coordinate) { return coordinate * kSquareMm; }

// Whether a square is on the 33 x 33 map at all.
bool onMap(MapSquare square);
// Whether a square can be part of a maze, the start area included.
bool inMazeArea(MapSquare square);

} // namespace ronny::pose

#endif
