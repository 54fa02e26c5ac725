#include "sim/mission_observer.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "sim/maze_paths.hpp"
#include "sim/robot_geometry.hpp"

namespace ronny::sim {

namespace {

Square required(std::optional<Square> square, const char *what)
{
    if (!square)
        throw std::invalid_argument(std::string("the maze has no single ") + what);
    return *square;
}

// Distance from a point to a square (0 inside it), in mm.
double distanceToSquare(Point p, Square square)
{
    const double x0 = square.col * kSquareMm, y0 = square.row * kSquareMm;
    const double dx = std::max({x0 - p.x, 0.0, p.x - (x0 + kSquareMm)});
    const double dy = std::max({y0 - p.y, 0.0, p.y - (y0 + kSquareMm)});
    return std::hypot(dx, dy);
}

} // namespace

MissionObserver::MissionObserver(const Maze &maze)
    : maze_(maze), start_(required(maze.start(), "start area")),
      entrance_(required(maze.entrance(), "entrance")), goal_(required(maze.goal(), "goal")), frame_(maze)
{
}

void MissionObserver::startPressed(SimTime now)
{
    if (phase_ == MissionPhase::WaitingForStart) {
        phase_ = MissionPhase::Mapping;
        startedAt_ = now;
    }
}

bool MissionObserver::overTime(SimTime now) const
{
    return startedAt_ && seconds(now - *startedAt_) > kMissionTimeLimitS;
}

double MissionObserver::depthIntoStartArea(Point centre) const
{
    // The start line is the side of the start area that faces the entrance.
    const double nx = start_.col - entrance_.col, ny = start_.row - entrance_.row;
    const Point middle = squareCentre(start_);
    const Point line{middle.x - nx * kSquareMm / 2, middle.y - ny * kSquareMm / 2};
    return (centre.x - line.x) * nx + (centre.y - line.y) * ny;
}

void MissionObserver::trackRescueLeg(Square square)
{
    if (square == start_) {
        leg_.clear();
        return;
    }
    if (leg_.empty() || leg_.back() != square)
        leg_.push_back(square);
}

void MissionObserver::update(SimTime now, const World &world)
{
    const Point centre = world.pose().position;
    const Square square = squareAt(centre);
    switch (phase_) {
    case MissionPhase::WaitingForStart:
    case MissionPhase::Finished: return;
    case MissionPhase::Mapping:
        goalReached_ = goalReached_ || square == goal_;
        if (goalReached_ && depthIntoStartArea(centre) > 0.0) {
            mappingEndedAt_ = now;
            phase_ = MissionPhase::Rescue;
        }
        return;
    case MissionPhase::Rescue:
        trackRescueLeg(square);
        if (world.package().drops() > dropsSeen_) {
            dropsSeen_ = world.package().drops();
            rescuePath_ = leg_;
        }
        // Fully across: the whole body inside the start area.
        if (dropsSeen_ > 0 && depthIntoStartArea(centre) >= kBodyRadiusMm) {
            rescueEndedAt_ = now;
            phase_ = MissionPhase::Finished;
        }
        return;
    }
}

MissionReport MissionObserver::report(const World &world, const PcStreamMonitor &stream) const
{
    MissionReport r;
    const SimTime begin = startedAt_.value_or(0);
    if (mappingEndedAt_)
        r.mappingTimeS = seconds(*mappingEndedAt_ - begin);
    if (mappingEndedAt_ && rescueEndedAt_)
        r.rescueTimeS = seconds(*rescueEndedAt_ - *mappingEndedAt_);
    r.optimalPathSquares = shortestPathSquares(maze_, entrance_, goal_);
    r.rescuePathSquares = static_cast<int>(rescuePath_.size());
    r.shortestPathCorrect = !rescuePath_.empty() && rescuePath_.front() == entrance_ &&
                            rescuePath_.back() == goal_ && r.rescuePathSquares == r.optimalPathSquares;
    r.collisions = world.collisions();

    for (const MapCoordinate &mapped : stream.mappedSquares()) {
        const Square square = frame_.toSquare(mapped);
        if (maze_.drivable(square) && maze_.at(square) != Cell::Start)
            ++r.squaresExplored;
        else
            ++r.squaresMisreported;
    }
    r.squaresDrivable = maze_.explorableSquares();

    const Package &package = world.package();
    const Point packageAt = package.place() == PackagePlace::InClaw    ? world.clawPoint()
                            : package.place() == PackagePlace::OnFloor ? package.position()
                                                                       : squareCentre(start_);
    r.packageInGoal = package.place() == PackagePlace::OnFloor && squareAt(packageAt) == goal_;
    r.packageOutsideGoalCm = r.packageInGoal ? 0.0 : std::ceil(distanceToSquare(packageAt, goal_) / 10.0);

    r.packagePickedUp = package.pickedUp();

    mission::ScoreInputs score;
    if (mappingEndedAt_)
        score.mappingTimeS = r.mappingTimeS;
    if (rescueEndedAt_)
        score.rescueTimeS = r.rescueTimeS;
    score.wrongPath = !r.shortestPathCorrect;
    score.packageOutsideGoalCm = r.packageOutsideGoalCm;
    score.pickedUpAutonomously = r.packagePickedUp;
    const mission::Score scored = mission::scoreOf(score);
    r.completed = scored.completed;
    r.totalTimeS = scored.totalS;
    return r;
}

} // namespace ronny::sim
