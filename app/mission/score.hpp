// The competition's score of one heat (docs/reference/2015-system.md section
// 10.2), the one implementation: the station's mission model, `ronny report`
// and the simulator's judge (`ronny mission`) all count with it.
//
//   mapping time  the start button -> the robot crosses the start line after mapping
//   rescue time   -> the robot has fully crossed the start line after the delivery
//   Mapping and rescue together may take at most 5 minutes, else the heat
//   scores 15 minutes.
//   total = mapping + 3 x rescue + penalties - bonus, with the penalties
//     a wrong shortest path                     +5 min
//     each manual correction of the direction   +1 min
//     the package outside the goal              +30 s per cm
//   and the bonus 30 s when the package was picked up autonomously (rather
//   than put into the claw by hand).
#ifndef RONNY_MISSION_SCORE_HPP
#define RONNY_MISSION_SCORE_HPP

#include <optional>

namespace ronny::mission {

constexpr double kTimeLimitS = 300.0;
constexpr double kOverTimeScoreS = 900.0;
constexpr double kWrongPathPenaltyS = 300.0;
constexpr double kManualCorrectionPenaltyS = 60.0;
constexpr double kPackagePenaltyPerCmS = 30.0;
constexpr double kAutonomousPickupBonusS = 30.0;

// What the score is made of. The times are empty while (or when) their end
// was not reached.
struct ScoreInputs {
    std::optional<double> mappingTimeS;
    std::optional<double> rescueTimeS;
    bool wrongPath = false;          // the rescue drive was not a shortest path
    int manualCorrections = 0;       // counted by the judge
    double packageOutsideGoalCm = 0; // measured by the judge; 0 inside the goal
    bool pickedUpAutonomously = false;
};

struct Score {
    bool completed = false; // both times known and together within the limit
    bool overTime = false;  // both known, but over the limit
    double totalS = kOverTimeScoreS;
    double penaltiesS = 0;  // counted only for a completed heat
    double bonusS = 0;
};

Score scoreOf(const ScoreInputs &inputs);

} // namespace ronny::mission

#endif
