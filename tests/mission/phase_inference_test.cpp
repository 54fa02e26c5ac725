// The phase of a robot that does not report it, inferred from what it sends:
// a 2015 robot's whole mission as its messages come (docs/reference/2015-system.md
// sections 2.3, 2.4 and 4.2: 0x31 once at the start press, 0x30 and 0x33 at
// every square, 0x35 for the goal, 0x41 summed to 100 mm, no position change
// during the grab's excursion, the whole map sent again at the end).
#include <gtest/gtest.h>

#include "tests/mission/event_script.hpp"
#include "mission/phase_inference.hpp"

using namespace ronny::mission;
using ronny::mission::test::EventScript;
using ronny::mission::test::us;

namespace {

struct Seen {
    double seconds;
    Phase phase;
    friend bool operator==(const Seen &a, const Seen &b) { return us(a.seconds) == us(b.seconds) && a.phase == b.phase; }
};

void PrintTo(const Seen &seen, std::ostream *out) { *out << seen.seconds << " s " << phaseName(seen.phase); }

std::vector<Seen> infer(const EventScript &script)
{
    PhaseInference inference;
    std::vector<PhaseChange> changes;
    for (const auto &timed : script.events())
        inference.apply(timed.timeUs, timed.event.message, changes);
    std::vector<Seen> seen;
    for (const PhaseChange &change : changes)
        seen.push_back({static_cast<double>(change.timeUs) / 1e6, change.phase});
    return seen;
}

// A 2015 robot in a corridor north of the start: the goal three squares up.
EventScript corridorMission2015()
{
    EventScript s;
    s.at(1.0).autonomous(); // the start press
    s.at(1.6).odometry2015(100);
    s.at(2.5).position(15, 16).explored(15, 16).wall(15, 15).wall(15, 17);
    s.at(3.5).position(14, 16).explored(14, 16).wall(14, 15).wall(14, 17);
    s.at(4.5).position(13, 16).explored(13, 16).wall(12, 16).goal(13, 16);
    // Return: the same corridor, squares sent again as the 2015 code did.
    s.at(6.0).position(14, 16).explored(14, 16).wall(14, 15).wall(14, 17);
    s.at(7.0).position(15, 16).explored(15, 16).wall(15, 15).wall(15, 17);
    s.at(8.0).position(16, 16).explored(16, 16);
    // Grab: out 400 mm at 0.5 m/s, a half turn, back 400 mm; the position
    // does not change. Then the navigation: a pause, the square ahead.
    for (double t : {8.6, 8.8, 9.0, 9.2, 10.6, 10.8, 11.0, 11.2, 12.0, 12.2, 12.4, 12.6})
        s.at(t).odometry2015(100);
    s.at(12.6).position(15, 16).explored(15, 16);
    s.at(13.6).position(14, 16).explored(14, 16);
    s.at(14.6).position(13, 16).explored(13, 16);
    // Drop: reversed one square.
    s.at(16.0).position(14, 16).explored(14, 16);
    s.at(17.0).position(15, 16).explored(15, 16);
    s.at(18.0).position(16, 16).explored(16, 16);
    // End: out into the start area, then the whole map again, 100 ms apart.
    s.at(20.0).explored(13, 16);
    s.at(20.1).wall(14, 15);
    s.at(20.2).explored(14, 16);
    s.at(20.3).wall(14, 17);
    s.at(20.4).wall(15, 15);
    s.at(20.5).explored(15, 16);
    s.at(20.6).wall(15, 17);
    return s;
}

TEST(PhaseInference, AWhole2015MissionGoesThroughEveryPhaseInOrder)
{
    const std::vector<Seen> expected = {
        {1.0, Phase::ENTER_MAZE},        // begun at the start press, seen at the first motion
        {2.5, Phase::SEARCH},            // the first square
        {4.5, Phase::RETURN},            // the goal
        {8.0, Phase::GRAB_PACKAGE},      // back at the start square
        // The next square after the 800 mm excursion; begun after the last
        // pause, as far as 100 mm steps tell (the first step after a pause
        // is taken as half a second's drive).
        {11.5, Phase::NAVIGATE_TO_GOAL},
        {14.6, Phase::DROP_PACKAGE},     // at the goal
        {16.0, Phase::END},              // backed out of it
        {20.0, Phase::DONE},             // the map sent again: six known squares in a row
    };
    EXPECT_EQ(infer(corridorMission2015()), expected);
}

TEST(PhaseInference, ASquareSentAgainAtARevisitIsNoResend)
{
    // Four known squares after a position (a square and three walls) are
    // what the 2015 robot sends at a square it knows; the run needs six.
    EventScript s = corridorMission2015();
    PhaseInference inference;
    std::vector<PhaseChange> changes;
    for (const auto &timed : s.events()) {
        if (timed.timeUs >= us(20.0))
            break;
        inference.apply(timed.timeUs, timed.event.message, changes);
    }
    EXPECT_EQ(inference.phase(), Phase::END);
}

TEST(PhaseInference, TheStartAreaPositionEndsTheMission)
{
    EventScript s;
    s.at(1.0).autonomous().at(1.2).odometry2015(100);
    s.at(2.0).position(16, 16).at(3.0).position(15, 16).at(4.0).goal(15, 16);
    s.at(5.0).position(16, 16);
    s.at(6.0).odometry2015(100).odometry2015(100).odometry2015(100).odometry2015(100);
    s.at(7.0).position(16, 16).at(8.0).position(15, 16).at(9.0).position(16, 16);
    s.at(10.0).position(17, 16); // this firmware reports the start area when it stops there
    const auto seen = infer(s);
    ASSERT_FALSE(seen.empty());
    EXPECT_EQ(seen.back(), (Seen{10.0, Phase::DONE}));
}

TEST(PhaseInference, TheManualSwitchAbortsARunningMission)
{
    EventScript s;
    s.at(1.0).autonomous().at(1.3).odometry2015(100).at(2.0).position(15, 16);
    s.at(3.0).manual();
    const std::vector<Seen> expected = {{1.0, Phase::ENTER_MAZE},
                                        {2.0, Phase::SEARCH},
                                        {3.0, Phase::ABORTED_MANUAL_SWITCH},
                                        {3.0, Phase::MANUAL}};
    EXPECT_EQ(infer(s), expected);
}

TEST(PhaseInference, MotionWithoutTheStartPressIsNoMission)
{
    // Manual driving, and a station that connected after the start: no 0x31.
    EventScript s;
    s.at(1.0).manual().at(1.5).odometry2015(100).at(2.0).position(15, 16);
    s.at(5.0).odometry2015(100).position(14, 16);
    EXPECT_EQ(infer(s), (std::vector<Seen>{{1.0, Phase::MANUAL}}));
}

TEST(PhaseInference, AStartPressLongBeforeTheMotionIsNotTheStart)
{
    // 0x31 at power-on, the robot left standing for a minute: the mission
    // clock starts with the motion.
    EventScript s;
    s.at(0.5).autonomous().at(61.0).odometry(5).at(62.0).position(16, 16);
    EXPECT_EQ(infer(s), (std::vector<Seen>{{61.0, Phase::ENTER_MAZE}, {62.0, Phase::SEARCH}}));
}

TEST(PhaseInference, ASecondStartBeginsAFreshMission)
{
    EventScript s = corridorMission2015();
    s.at(30.0).autonomous().at(30.4).odometry2015(100).at(31.0).position(15, 16).explored(15, 16);
    const auto seen = infer(s);
    ASSERT_GE(seen.size(), 3u);
    EXPECT_EQ(seen[seen.size() - 3], (Seen{30.0, Phase::IDLE}));
    EXPECT_EQ(seen[seen.size() - 2], (Seen{30.0, Phase::ENTER_MAZE}));
    EXPECT_EQ(seen.back(), (Seen{31.0, Phase::SEARCH}));
}

} // namespace
