#include "sim/maze.hpp"

#include <stdexcept>

namespace ronny::sim {

Square neighbour(Square square, GridDirection direction)
{
    switch (direction) {
    case GridDirection::North: return {square.row - 1, square.col};
    case GridDirection::East: return {square.row, square.col + 1};
    case GridDirection::South: return {square.row + 1, square.col};
    case GridDirection::West: return {square.row, square.col - 1};
    }
    return square;
}

Maze::Maze(int rows, int cols, Cell fill) : rows_(rows), cols_(cols)
{
    if (rows < 0 || cols < 0)
        throw std::invalid_argument("maze size must not be negative");
    cells_.assign(static_cast<size_t>(rows) * static_cast<size_t>(cols), fill);
}

void Maze::set(Square square, Cell cell)
{
    if (!contains(square))
        throw std::out_of_range("square outside the maze");
    cells_[static_cast<size_t>(square.row) * static_cast<size_t>(cols_) +
           static_cast<size_t>(square.col)] = cell;
}

std::vector<Square> Maze::squaresOf(Cell cell) const
{
    std::vector<Square> found;
    for (int row = 0; row < rows_; ++row)
        for (int col = 0; col < cols_; ++col)
            if (at({row, col}) == cell)
                found.push_back({row, col});
    return found;
}

int Maze::explorableSquares() const
{
    int count = 0;
    for (const Square &square : drivableSquares())
        count += at(square) != Cell::Start ? 1 : 0;
    return count;
}

std::vector<Square> Maze::drivableSquares() const
{
    std::vector<Square> found;
    for (int row = 0; row < rows_; ++row)
        for (int col = 0; col < cols_; ++col)
            if (drivable({row, col}))
                found.push_back({row, col});
    return found;
}

static std::optional<Square> onlyOne(const std::vector<Square> &squares)
{
    if (squares.size() != 1)
        return std::nullopt;
    return squares.front();
}

std::optional<Square> Maze::start() const { return onlyOne(squaresOf(Cell::Start)); }

std::optional<Square> Maze::goal() const { return onlyOne(squaresOf(Cell::Goal)); }

std::optional<Square> Maze::entrance() const
{
    const auto startArea = start();
    if (!startArea)
        return std::nullopt;
    std::vector<Square> open;
    for (GridDirection direction : kAllGridDirections) {
        const Square next = neighbour(*startArea, direction);
        if (drivable(next))
            open.push_back(next);
    }
    return onlyOne(open);
}

int Maze::sourceLine(int row) const
{
    if (row >= 0 && static_cast<size_t>(row) < sourceLines_.size())
        return sourceLines_[static_cast<size_t>(row)];
    return row + 1;
}

} // namespace ronny::sim
