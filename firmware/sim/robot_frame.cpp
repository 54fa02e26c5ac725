#include "sim/robot_frame.hpp"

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

} // namespace ronny::sim
