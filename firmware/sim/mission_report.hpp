// The score of one autonomous mission, per the competition rules (2015
// system section 10.2, counted by app/mission/score.hpp, as the station
// counts it), and its JSON form for `ronny mission --json`.
#ifndef RONNY_SIM_MISSION_REPORT_HPP
#define RONNY_SIM_MISSION_REPORT_HPP

#include <string>

#include "mission/score.hpp"

namespace ronny::sim {

// Mapping + rescue may take this long; otherwise the heat scores 15 minutes.
constexpr double kMissionTimeLimitS = mission::kTimeLimitS;

struct MissionReport {
    bool completed = false;          // mapped, delivered and back across the start line in time
    double mappingTimeS = 0.0;       // start button -> start line crossed after mapping
    double rescueTimeS = 0.0;        // -> start line fully crossed after the delivery
    double totalTimeS = 0.0;         // mapping + 3 x rescue + penalties - the pick-up bonus
    bool shortestPathCorrect = false;// the rescue drive took a shortest path
    int rescuePathSquares = 0;       // squares driven from the entrance to the goal, both counted
    int optimalPathSquares = 0;      // squares on a shortest path, both counted
    int collisions = 0;
    int squaresExplored = 0;         // maze squares the robot reported as drivable
    int squaresDrivable = 0;         // drivable squares of the maze (start area not counted)
    int squaresMisreported = 0;      // reported drivable but blocked in the maze (a lost position)
    bool packageInGoal = false;
    double packageOutsideGoalCm = 0.0;
    bool packagePickedUp = false;    // by the claw in the start area: the rules' autonomous pick-up

    // Exit status rule of `ronny mission`: success only when everything went right.
    bool success() const
    {
        return completed && shortestPathCorrect && collisions == 0 && packageInGoal;
    }
};

// One JSON object with exactly the keys docs/maze-format.md lists (and in its
// order); squaresMisreported and packageOutsideGoalCm appear only in the text.
std::string missionReportJson(const MissionReport &report);
// A few human-readable lines.
std::string missionReportText(const MissionReport &report);

} // namespace ronny::sim

#endif
