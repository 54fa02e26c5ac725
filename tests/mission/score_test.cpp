// The score of a heat against cases computed by hand from the competition
// rules (docs/reference/2015-system.md section 10.2): total = mapping + 3 x
// rescue + penalties - the pick-up bonus; 15 minutes when mapping and rescue
// took more than five minutes together or the heat did not finish.
#include <gtest/gtest.h>

#include "mission/score.hpp"

using namespace ronny::mission;

namespace {

ScoreInputs finished(double mapping, double rescue)
{
    ScoreInputs in;
    in.mappingTimeS = mapping;
    in.rescueTimeS = rescue;
    return in;
}

TEST(Score, MappingPlusThreeTimesRescue)
{
    const Score s = scoreOf(finished(60.0, 30.0));
    EXPECT_TRUE(s.completed);
    EXPECT_FALSE(s.overTime);
    EXPECT_DOUBLE_EQ(s.totalS, 150.0); // 60 + 3 x 30
    EXPECT_DOUBLE_EQ(s.penaltiesS, 0.0);
    EXPECT_DOUBLE_EQ(s.bonusS, 0.0);
}

TEST(Score, TheAutonomousPickUpEarnsThirtySeconds)
{
    ScoreInputs in = finished(41.2, 17.5);
    in.pickedUpAutonomously = true;
    const Score s = scoreOf(in);
    EXPECT_DOUBLE_EQ(s.bonusS, 30.0);
    EXPECT_NEAR(s.totalS, 41.2 + 52.5 - 30.0, 1e-9); // 63.7
}

TEST(Score, EveryPenaltyAddsUp)
{
    ScoreInputs in = finished(90.0, 40.0);
    in.wrongPath = true;             // +5 min
    in.manualCorrections = 2;        // +2 x 1 min
    in.packageOutsideGoalCm = 3.0;   // +3 x 30 s
    in.pickedUpAutonomously = true;  // -30 s
    const Score s = scoreOf(in);
    EXPECT_TRUE(s.completed);
    EXPECT_DOUBLE_EQ(s.penaltiesS, 300.0 + 120.0 + 90.0);
    EXPECT_DOUBLE_EQ(s.totalS, 90.0 + 120.0 + 510.0 - 30.0); // 690
}

TEST(Score, FiveMinutesExactlyStillCounts)
{
    const Score s = scoreOf(finished(200.0, 100.0));
    EXPECT_TRUE(s.completed);
    EXPECT_DOUBLE_EQ(s.totalS, 500.0);
}

TEST(Score, OverFiveMinutesScoresFifteenWhateverElse)
{
    ScoreInputs in = finished(200.0, 100.5);
    in.pickedUpAutonomously = true;
    in.manualCorrections = 4;
    const Score s = scoreOf(in);
    EXPECT_FALSE(s.completed);
    EXPECT_TRUE(s.overTime);
    EXPECT_DOUBLE_EQ(s.totalS, 900.0);
    EXPECT_DOUBLE_EQ(s.penaltiesS, 0.0);
}

// An aborted heat never crossed the line after the delivery.
TEST(Score, AnUnfinishedOrAbortedHeatScoresFifteenMinutes)
{
    ScoreInputs mappedOnly;
    mappedOnly.mappingTimeS = 48.0;
    const Score aborted = scoreOf(mappedOnly);
    EXPECT_FALSE(aborted.completed);
    EXPECT_FALSE(aborted.overTime);
    EXPECT_DOUBLE_EQ(aborted.totalS, 900.0);
    EXPECT_DOUBLE_EQ(scoreOf(ScoreInputs{}).totalS, 900.0);
}

} // namespace
