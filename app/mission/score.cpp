#include "mission/score.hpp"

namespace ronny::mission {

Score scoreOf(const ScoreInputs &in)
{
    Score score;
    if (!in.mappingTimeS || !in.rescueTimeS)
        return score; // not finished: the heat scores as over time
    if (*in.mappingTimeS + *in.rescueTimeS > kTimeLimitS) {
        score.overTime = true;
        return score;
    }
    score.completed = true;
    score.penaltiesS = (in.wrongPath ? kWrongPathPenaltyS : 0.0) +
                       kManualCorrectionPenaltyS * in.manualCorrections +
                       kPackagePenaltyPerCmS * in.packageOutsideGoalCm;
    score.bonusS = in.pickedUpAutonomously ? kAutonomousPickupBonusS : 0.0;
    score.totalS = *in.mappingTimeS + 3.0 * *in.rescueTimeS + score.penaltiesS - score.bonusS;
    return score;
}

} // namespace ronny::mission
