// Test runs of the simulated robot (the real control unit's regulator in a
// simulated maze): KP doubled holds the line tighter and swings across it
// more often, and the score computed from what the PC received says so, as
// the simulator's true pose does.
#include <gtest/gtest.h>

#include <cstdio>

#include "runscore/run_scorer.hpp"
#include "tests/runscore/simulated_run.hpp"

using namespace ronny::runscore;
using namespace ronny::test;

namespace {
struct ScoredRun {
    RunScorer scorer;
    TrueLineKeeping truth;
};

ScoredRun scoredRun(int kpByte)
{
    SimulatedRunOptions options;
    options.maze = std::string(RONNY_MAZE_DIR) + "/09-goal-far.txt"; // long corridors
    options.kpByte = static_cast<uint8_t>(kpByte);
    options.seconds = 30;
    const SimulatedRun run = simulatedRun(options);
    ScoredRun scored;
    scored.scorer.apply(run.events);
    scored.scorer.finish();
    scored.truth = run.truth;
    const ErrorStatistics &total = scored.scorer.total();
    std::printf("KP %d: %d straights, %.1f m, %d readings: RMS %.1f mm, peak %d mm, %.2f crossings/m; "
                "true pose: RMS offset %.1f mm, %.2f crossings/m\n",
                kpByte * RONNY_GAIN_UNIT, scored.scorer.straightCount(), total.lengthMm() / 1000, total.samples(),
                total.rmsMm(), total.peakMm(), total.crossingsPerMetre(), run.truth.rmsOffsetMm,
                run.truth.crossingsPerMetre());
    return scored;
}
} // namespace

TEST(SimulatedRuns, KpDoubledGivesASmallerErrorAndMoreCrossingsThanTheDefault)
{
    const ScoredRun standard = scoredRun(100); // KP 3200, the firmware's default
    const ScoredRun doubled = scoredRun(200);  // KP 6400
    // Both scored what the robot reported it ran.
    ASSERT_EQ(standard.scorer.byGains().size(), 1u);
    EXPECT_EQ(standard.scorer.byGains()[0].first.kp, 3200);
    ASSERT_EQ(doubled.scorer.byGains().size(), 1u);
    EXPECT_EQ(doubled.scorer.byGains()[0].first.kp, 6400);
    // Enough driving to compare: metres of straights, readings in them.
    for (const ScoredRun *run : {&standard, &doubled}) {
        EXPECT_GE(run->scorer.straightCount(), 4);
        EXPECT_GT(run->scorer.total().lengthMm(), 10'000.0);
        EXPECT_GT(run->scorer.total().samples(), 60);
    }
    // Measurably different, in the direction a stiffer P term goes.
    EXPECT_LT(doubled.scorer.total().rmsMm(), 0.8 * standard.scorer.total().rmsMm());
    EXPECT_LE(doubled.scorer.total().peakMm(), standard.scorer.total().peakMm());
    EXPECT_GT(doubled.scorer.total().crossingsPerMetre(), 1.5 * standard.scorer.total().crossingsPerMetre());
    // The simulator's true pose agrees.
    EXPECT_LT(doubled.truth.rmsOffsetMm, standard.truth.rmsOffsetMm);
    EXPECT_GT(doubled.truth.crossingsPerMetre(), standard.truth.crossingsPerMetre());
}
