#include "sim/mission_report.hpp"

#include <cmath>
#include <sstream>

#include <nlohmann/json.hpp>

namespace ronny::sim {

namespace {
// Times to the millisecond: the clock is exact, more digits are noise to a reader.
double ms(double seconds) { return std::round(seconds * 1000.0) / 1000.0; }
} // namespace

std::string missionReportJson(const MissionReport &r)
{
    nlohmann::ordered_json json;
    json["completed"] = r.completed;
    json["mapping_time_s"] = ms(r.mappingTimeS);
    json["rescue_time_s"] = ms(r.rescueTimeS);
    json["total_time_s"] = ms(r.totalTimeS);
    json["shortest_path_correct"] = r.shortestPathCorrect;
    json["rescue_path_squares"] = r.rescuePathSquares;
    json["optimal_path_squares"] = r.optimalPathSquares;
    json["collisions"] = r.collisions;
    json["squares_explored"] = r.squaresExplored;
    json["squares_drivable"] = r.squaresDrivable;
    json["package_in_goal"] = r.packageInGoal;
    json["package_picked_up"] = r.packagePickedUp;
    return json.dump();
}

std::string missionReportText(const MissionReport &r)
{
    std::ostringstream text;
    text.setf(std::ios::fixed);
    text.precision(1);
    text << "completed:        " << (r.completed ? "yes" : "no") << '\n'
         << "mapping time:     " << r.mappingTimeS << " s\n"
         << "rescue time:      " << r.rescueTimeS << " s\n"
         << "total time:       " << r.totalTimeS << " s (mapping + 3 x rescue + penalties"
         << (r.packagePickedUp ? " - 30 s for the pick-up" : "") << ")\n"
         << "shortest path:    " << (r.shortestPathCorrect ? "yes" : "no") << " (" << r.rescuePathSquares
         << " squares driven, " << r.optimalPathSquares << " optimal)\n"
         << "collisions:       " << r.collisions << '\n'
         << "squares explored: " << r.squaresExplored << " of " << r.squaresDrivable;
    if (r.squaresMisreported > 0)
        text << " (and " << r.squaresMisreported << " reported drivable that are blocked)";
    text << '\n'
         << "package in goal:  " << (r.packageInGoal ? "yes" : "no");
    if (!r.packageInGoal)
        text << " (" << r.packageOutsideGoalCm << " cm outside)";
    text << '\n';
    return text.str();
}

} // namespace ronny::sim
