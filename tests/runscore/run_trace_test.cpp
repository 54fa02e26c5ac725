// Runs as the overlay sets them side by side: aligned at the start button
// (pressed 1 s after power-on in these runs), with the settings in force,
// every reading, the scored ones marked; and their CSV.
#include <gtest/gtest.h>

#include <sstream>

#include "runscore/overlay_csv.hpp"
#include "runscore/run_trace.hpp"
#include "tests/runscore/simulated_run.hpp"

using namespace ronny::runscore;
using namespace ronny::test;

namespace {
RunTrace traceOfSimulatedRun(uint8_t kpByte)
{
    SimulatedRunOptions options;
    options.maze = std::string(RONNY_MAZE_DIR) + "/09-goal-far.txt";
    options.kpByte = kpByte;
    options.seconds = 12;
    TraceBuilder builder;
    for (const auto &event : simulatedRun(options).events) {
        builder.apply(event);
    }
    return builder.finish();
}

std::vector<std::string> lines(const std::string &text)
{
    std::vector<std::string> out;
    std::istringstream in(text);
    for (std::string line; std::getline(in, line);) {
        out.push_back(line);
    }
    return out;
}
} // namespace

TEST(RunTrace, IsAlignedAtTheStartButtonWithTheSettingsInForceAndItsScoredReadingsMarked)
{
    const RunTrace trace = traceOfSimulatedRun(200);
    ASSERT_TRUE(trace.startUs);
    // simulatedRun presses start 1 s after power-on; the PC hears it with the
    // next 10 ms slice.
    EXPECT_GE(*trace.startUs, 1'000'000u);
    EXPECT_LE(*trace.startUs, 1'020'000u);
    ASSERT_TRUE(trace.gains);
    EXPECT_EQ(trace.gains->kp, 6400);
    EXPECT_EQ(trace.gains->kd, 4640);
    EXPECT_FALSE(trace.gainsChanged);
    // Every reading, 5 a second, from power-on.
    EXPECT_NEAR(static_cast<double>(trace.points.size()), 13.0 * 5, 3);
    int marked = 0;
    for (const TracePoint &point : trace.points) {
        marked += point.onStraight ? 1 : 0;
        if (point.onStraight) {
            EXPECT_GT(point.timeUs, *trace.startUs);
            EXPECT_TRUE(point.error.regulated());
        }
    }
    EXPECT_GT(trace.score.stretches(), 0);
    EXPECT_EQ(marked, trace.score.samples());
}

TEST(RunTrace, TheCsvHasARowPerReadingOfEachRunOnTheCommonTimeAxis)
{
    const RunTrace standard = traceOfSimulatedRun(100);
    const RunTrace doubled = traceOfSimulatedRun(200);
    std::ostringstream csv;
    ASSERT_TRUE(writeOverlayCsv(csv, {{"a.ronnyrec", &standard}, {"b, doubled.ronnyrec", &doubled}}));
    const std::vector<std::string> rows = lines(csv.str());
    ASSERT_EQ(rows.size(), 1 + standard.points.size() + doubled.points.size());
    EXPECT_EQ(rows[0], "run,file,kp,kd,trim,t_s,error_mm,regulated,on_straight,left_rear_mm,left_front_mm,"
                       "right_front_mm,right_rear_mm,front_mm");
    // Power-on comes a second before the start: the first reading at -1 s.
    EXPECT_EQ(rows[1].rfind("1,a.ronnyrec,3200,4640,", 0), 0u) << rows[1];
    EXPECT_NE(rows[1].find(",-1.000000,"), std::string::npos) << rows[1];
    const std::string &secondRun = rows[1 + standard.points.size()];
    EXPECT_EQ(secondRun.rfind("2,\"b, doubled.ronnyrec\",6400,4640,", 0), 0u) << secondRun;
}
