#include "sim/robot_frame.hpp"

#include <cmath>
#include <stdexcept>

namespace ronny::sim {

RobotFrame::RobotFrame(const Maze &maze)
{
    const auto start = maze.start();
    const auto entrance = maze.entrance();
    if (!start || !entrance)
        throw std::invalid_argument("the maze needs one start area with one entrance");
    entrance_ = *entrance;
    northRow_ = entrance->row - start->row;
    northCol_ = entrance->col - start->col;
    north_ = northRow_ == -1 ? GridDirection::North
             : northRow_ == 1 ? GridDirection::South
             : northCol_ == 1 ? GridDirection::East
                              : GridDirection::West;
}

// "East" is north turned a quarter clockwise: (row, col) step (c, -r).
MapCoordinate RobotFrame::toMap(Square square) const
{
    const int dRow = square.row - entrance_.row;
    const int dCol = square.col - entrance_.col;
    const int ahead = dRow * northRow_ + dCol * northCol_;
    const int right = dRow * northCol_ - dCol * northRow_;
    return {kMapStart.x - ahead, kMapStart.y + right};
}

Square RobotFrame::toSquare(MapCoordinate coordinate) const
{
    const int ahead = kMapStart.x - coordinate.x;
    const int right = coordinate.y - kMapStart.y;
    // Inverse of toMap: offset = ahead * north + right * east, east = (c, -r).
    return {entrance_.row + ahead * northRow_ + right * northCol_,
            entrance_.col + ahead * northCol_ - right * northRow_};
}

MapPose RobotFrame::toMapPose(const Pose &pose) const
{
    // The same turn as toMap, on millimetres from the entrance square's
    // centre (plane.hpp: x along the file's columns, y along its rows).
    const Point entrance = squareCentre(entrance_);
    const double dRow = pose.position.y - entrance.y;
    const double dCol = pose.position.x - entrance.x;
    const double ahead = dRow * northRow_ + dCol * northCol_;
    const double right = dRow * northCol_ - dCol * northRow_;
    // The heading as a unit step on the file's grid, turned the same way.
    const double headingRow = std::sin(pose.heading);
    const double headingCol = std::cos(pose.heading);
    const double headingAhead = headingRow * northRow_ + headingCol * northCol_;
    const double headingRight = headingRow * northCol_ - headingCol * northRow_;
    // Counter-clockwise from north: towards the left, away from the right.
    double degrees = std::atan2(-headingRight, headingAhead) * 180.0 / M_PI;
    if (degrees < 0)
        degrees += 360.0;
    return {kMapStart.x * kSquareMm - ahead, kMapStart.y * kSquareMm + right, degrees};
}

} // namespace ronny::sim
