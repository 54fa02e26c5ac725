// The maze model: a grid of 400 x 400 mm squares, each blocked or drivable.
// Reading, writing, checking and generating mazes live in their own files
// (maze_file, maze_check, maze_generate); this is only the grid itself.
#ifndef RONNY_SIM_MAZE_HPP
#define RONNY_SIM_MAZE_HPP

#include <optional>
#include <vector>

namespace ronny::sim {

// Edge length of one maze square.
constexpr double kSquareMm = 400.0;

// What a square of the maze file holds; the enumerator values are the file's characters.
enum class Cell : char { Blocked = '#', Open = '.', Goal = 'G', Start = 'S' };

// A square of the grid: row 0 is the file's first maze line, column 0 its first character.
struct Square {
    int row = 0;
    int col = 0;
    bool operator==(const Square &other) const { return row == other.row && col == other.col; }
    bool operator!=(const Square &other) const { return !(*this == other); }
    bool operator<(const Square &other) const
    {
        return row != other.row ? row < other.row : col < other.col;
    }
};

// Directions on the grid as drawn in the file: north is up (row - 1).
enum class GridDirection { North = 0, East = 1, South = 2, West = 3 };

constexpr GridDirection kAllGridDirections[] = {GridDirection::North, GridDirection::East,
                                                GridDirection::South, GridDirection::West};

Square neighbour(Square square, GridDirection direction);

class Maze {
public:
    Maze() = default;
    Maze(int rows, int cols, Cell fill = Cell::Blocked);

    int rows() const { return rows_; }
    int cols() const { return cols_; }
    bool contains(Square square) const
    {
        return square.row >= 0 && square.row < rows_ && square.col >= 0 && square.col < cols_;
    }

    // Blocked for a square outside the grid: walls stand at the grid edge.
    // Inline: the world asks it for the squares around the robot at every step.
    Cell at(Square square) const
    {
        if (!contains(square))
            return Cell::Blocked;
        return cells_[static_cast<size_t>(square.row) * static_cast<size_t>(cols_) +
                      static_cast<size_t>(square.col)];
    }
    void set(Square square, Cell cell);
    bool drivable(Square square) const { return at(square) != Cell::Blocked; }

    // Every square holding a cell, in row-major order.
    std::vector<Square> squaresOf(Cell cell) const;
    // Drivable squares, the start area included.
    std::vector<Square> drivableSquares() const;
    // How many squares a mission can explore: the drivable ones but the
    // start area (the judge's and the station's "of" of squares explored).
    int explorableSquares() const;

    // The single start area and goal (nullopt when there is not exactly one).
    std::optional<Square> start() const;
    std::optional<Square> goal() const;
    // The drivable square next to the start area (nullopt unless there is
    // exactly one start area with exactly one drivable neighbour).
    std::optional<Square> entrance() const;

    // The line of the source file a row came from (1-based), for messages.
    // A maze built in code reports row + 1.
    int sourceLine(int row) const;
    void setSourceLines(std::vector<int> lines) { sourceLines_ = std::move(lines); }

private:
    int rows_ = 0;
    int cols_ = 0;
    std::vector<Cell> cells_;
    std::vector<int> sourceLines_;
};

} // namespace ronny::sim

#endif
