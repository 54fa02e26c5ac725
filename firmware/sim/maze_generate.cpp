#include "sim/maze_generate.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

#include "sim/maze_check.hpp"
#include "sim/random.hpp"

namespace ronny::sim {

namespace {

// The lattice: squares at even (row, col) inside the box are "rooms"; the
// square between two neighbouring rooms is a passage that may be opened.
// Squares at odd (row, col) always stay blocked, so no 2 x 2 drivable block
// can ever appear, loops or not.
struct Lattice {
    int rooms; // per side
    Square roomSquare(int r, int c) const { return {2 * r, 2 * c}; }
};

struct Passage {
    int r1, c1, r2, c2; // the two rooms it joins
};

void open(Maze &maze, const Lattice &lattice, const Passage &passage)
{
    const Square a = lattice.roomSquare(passage.r1, passage.c1);
    const Square b = lattice.roomSquare(passage.r2, passage.c2);
    maze.set(a, Cell::Open);
    maze.set(b, Cell::Open);
    maze.set({(a.row + b.row) / 2, (a.col + b.col) / 2}, Cell::Open);
}

struct Room {
    int r, c;
};

// Grows the tree from `first` until `target` rooms are in it. The newest
// room grows on three times in four (depth first: long corridors), a random
// one otherwise (branches). Returns which rooms were reached.
std::vector<bool> growTree(Maze &maze, const Lattice &lattice, Room first, int target, Random &random)
{
    const int n = lattice.rooms;
    std::vector<bool> reached(static_cast<size_t>(n * n), false);
    auto isReached = [&](Room room) { return reached[static_cast<size_t>(room.r * n + room.c)]; };
    std::vector<Room> growing{first};
    reached[static_cast<size_t>(first.r * n + first.c)] = true;
    maze.set(lattice.roomSquare(first.r, first.c), Cell::Open);
    int count = 1;
    const int dr[] = {-1, 0, 1, 0};
    const int dc[] = {0, 1, 0, -1};
    while (!growing.empty() && count < target) {
        const size_t pick = random.below(4) < 3 ? growing.size() - 1 : random.below(growing.size());
        const Room room = growing[pick];
        std::vector<Room> fresh;
        for (int d = 0; d < 4; ++d) {
            const Room next{room.r + dr[d], room.c + dc[d]};
            if (next.r >= 0 && next.r < n && next.c >= 0 && next.c < n && !isReached(next))
                fresh.push_back(next);
        }
        if (fresh.empty()) {
            growing.erase(growing.begin() + static_cast<long>(pick));
            continue;
        }
        const Room next = fresh[random.below(fresh.size())];
        reached[static_cast<size_t>(next.r * n + next.c)] = true;
        ++count;
        open(maze, lattice, {room.r, room.c, next.r, next.c});
        growing.push_back(next);
    }
    return reached;
}

// Opens passages between rooms the tree reached (never new rooms).
void openLoops(Maze &maze, const Lattice &lattice, const std::vector<bool> &reached, int loops, Random &random)
{
    std::vector<Passage> closed;
    const int n = lattice.rooms;
    auto isReached = [&](int r, int c) { return reached[static_cast<size_t>(r * n + c)]; };
    for (int r = 0; r < n; ++r)
        for (int c = 0; c < n; ++c) {
            if (!isReached(r, c))
                continue;
            if (c + 1 < n && isReached(r, c + 1) && !maze.drivable({2 * r, 2 * c + 1}))
                closed.push_back({r, c, r, c + 1});
            if (r + 1 < n && isReached(r + 1, c) && !maze.drivable({2 * r + 1, 2 * c}))
                closed.push_back({r, c, r + 1, c});
        }
    for (int i = 0; i < loops && !closed.empty(); ++i) {
        const size_t pick = random.below(closed.size());
        open(maze, lattice, closed[pick]);
        closed.erase(closed.begin() + static_cast<long>(pick));
    }
}

} // namespace

Maze generateMaze(const MazeGenerateOptions &options)
{
    if (options.size < 3 || options.size > kMaxMazeSquares || options.size % 2 == 0)
        throw std::invalid_argument("maze size must be odd and between 3 and " +
                                    std::to_string(kMaxMazeSquares));
    if (options.loops < 0)
        throw std::invalid_argument("the number of loops must not be negative");
    if (!(options.fill > 0.0 && options.fill <= 1.0))
        throw std::invalid_argument("the fill must be more than 0 and at most 1");
    Random random(options.seed);
    const Lattice lattice{(options.size + 1) / 2};
    const int rooms = lattice.rooms * lattice.rooms;
    // The entrance room and the goal need two rooms at least.
    const int target = std::max(2, static_cast<int>(std::ceil(options.fill * rooms)));
    // One extra row below the box holds the start area.
    Maze maze(options.size + 1, options.size);
    const Room entrance{lattice.rooms - 1, static_cast<int>(random.below(static_cast<uint64_t>(lattice.rooms)))};
    const std::vector<bool> reached = growTree(maze, lattice, entrance, target, random);
    openLoops(maze, lattice, reached, options.loops, random);
    maze.set({options.size, 2 * entrance.c}, Cell::Start);

    // The goal: any reached room but the entrance.
    std::vector<int> candidates;
    for (int room = 0; room < rooms; ++room)
        if (reached[static_cast<size_t>(room)] && room != entrance.r * lattice.rooms + entrance.c)
            candidates.push_back(room);
    const int goalRoom = candidates[random.below(candidates.size())];
    maze.set(lattice.roomSquare(goalRoom / lattice.rooms, goalRoom % lattice.rooms), Cell::Goal);
    return maze;
}

} // namespace ronny::sim
