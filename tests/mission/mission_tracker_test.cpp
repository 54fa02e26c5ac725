// The mission as the station follows it, on sessions written out by hand:
// the phases the robot reports, the judge's instants timed from the tape and
// the odometry (worked out by hand below), the score, an aborted and an
// unfinished mission, and the live clock.
#include <gtest/gtest.h>

#include <algorithm>

#include "tests/mission/event_script.hpp"
#include "mission/mission_tracker.hpp"

using namespace ronny::mission;
using ronny::mission::test::EventScript;
using ronny::mission::test::us;

namespace {

// A corridor north of the start, the goal at (13, 16), three squares up.
// The robot reports its phases; the comm unit relays odometry every 0.2 s.
EventScript reportedMission()
{
    EventScript s;
    s.at(0.0).regulator(100, 145, 4).phase(Phase::IDLE, 17, 16);
    s.at(1.0).autonomous().regulator(100, 145, 4).phase(Phase::ENTER_MAZE, 17, 16);
    s.at(2.0).position(16, 16).phase(Phase::SEARCH, 16, 16).explored(16, 16).wall(16, 15).wall(16, 17);
    s.at(3.0).position(15, 16).explored(15, 16).wall(15, 15).wall(15, 17);
    s.at(4.0).position(14, 16).explored(14, 16).wall(14, 15).wall(14, 17);
    s.at(5.0).position(13, 16).explored(13, 16).wall(12, 16).wall(13, 15).wall(13, 17);
    s.at(5.0).goal(13, 16).phase(Phase::RETURN, 13, 16);
    s.at(8.0).position(16, 16).phase(Phase::GRAB_PACKAGE, 16, 16);
    // The drive out after the turn and the claw: 50 mm a relay, 250 mm/s;
    // the tape under the axle at 20.75 s.
    for (int i = 1; i <= 8; ++i) {
        s.at(20.0 + 0.2 * i).odometry(50);
        if (i == 3)
            s.at(20.75).tape();
    }
    // ... on to 400 mm, and back in.
    for (int i = 1; i <= 8; ++i)
        s.at(22.0 + 0.2 * i).odometry(50);
    s.at(25.0).phase(Phase::NAVIGATE_TO_GOAL, 17, 16).position(16, 16);
    s.at(26.0).position(15, 16).at(27.0).position(14, 16).at(28.0).position(13, 16);
    s.at(28.0).phase(Phase::DROP_PACKAGE, 13, 16);
    s.at(30.0).position(14, 16).phase(Phase::END, 14, 16);
    s.at(31.0).position(15, 16).at(32.0).position(16, 16);
    // Home: 40 mm a relay (200 mm/s); the tape at 32.5 s.
    for (int i = 1; i <= 10; ++i) {
        s.at(32.0 + 0.2 * i).odometry(40);
        if (i == 2)
            s.at(32.5).tape();
    }
    s.at(34.5).position(17, 16).phase(Phase::DONE, 17, 16);
    return s;
}

MissionTracker track(const EventScript &script, bool finish = true)
{
    MissionTracker tracker;
    tracker.apply(script.events());
    if (finish)
        tracker.finish();
    return tracker;
}

TEST(MissionTracker, AReportedMissionIsTimedFromTheTapeAndTheOdometry)
{
    const MissionTracker tracker = track(reportedMission());
    ASSERT_EQ(tracker.missions().size(), 1u);
    const Mission &m = tracker.missions().front();
    EXPECT_EQ(tracker.phaseSource(), PhaseSource::Reported);
    ASSERT_TRUE(m.startUs);
    EXPECT_EQ(*m.startUs, us(1.0));
    // Mapping: the tape at 20.75 s, the centre on the line: 19.75 s.
    ASSERT_TRUE(m.mappingEndUs);
    EXPECT_EQ(*m.mappingEndUs, us(20.75));
    // Rescue: the tape at 32.5 s, half way between the relays of 32.4 s
    // (80 mm since 32.0) and 32.6 s (120 mm): 100 mm. The body is across at
    // 163.5 mm: between 32.8 s (160 mm) and 33.0 s (200 mm), 3.5 / 40 of
    // the way: 32.8175 s.
    ASSERT_TRUE(m.rescueEndUs);
    EXPECT_EQ(*m.rescueEndUs, us(32.8175));
    EXPECT_NEAR(*tracker.mappingTimeS(m), 19.75, 1e-9);
    EXPECT_NEAR(*tracker.rescueTimeS(m), 12.0675, 1e-9);

    EXPECT_EQ(m.goal, (Square{13, 16}));
    EXPECT_EQ(m.pickedUpUs, us(25.0));
    EXPECT_EQ(m.droppedUs, us(30.0));
    EXPECT_TRUE(m.suppliesDelivered());
    EXPECT_EQ(m.rescuePath.size(), 4u); // (16,16) .. (13,16)
    EXPECT_EQ(m.map.squaresExplored(), 4);
    ASSERT_TRUE(m.regulator);
    EXPECT_EQ(m.regulator->kdByte, 145);
    // 400 mm out and back (grab) and 400 mm home: 1,200 mm.
    EXPECT_DOUBLE_EQ(m.distanceMm, 1200.0);

    const Score score = tracker.scoreOf(m);
    EXPECT_TRUE(score.completed);
    EXPECT_DOUBLE_EQ(score.bonusS, 30.0);
    EXPECT_NEAR(score.totalS, 19.75 + 3 * 12.0675 - 30.0, 1e-9); // 25.9525
    EXPECT_EQ(tracker.resultOf(m), MissionResult::Completed);

    const MissionStatus status = tracker.status();
    EXPECT_EQ(status.phase, Phase::DONE);
    EXPECT_TRUE(status.goalFound);
    EXPECT_TRUE(status.suppliesDelivered);
    EXPECT_EQ(status.shortestPath, true);
    EXPECT_TRUE(status.shortestPathProven); // walls on both sides: nothing shorter possible
    EXPECT_NEAR(*status.clockS, 31.8175, 1e-9); // the clock stops at the line
}

TEST(MissionTracker, TheTimelineHasEveryStepInOrder)
{
    const MissionTracker tracker = track(reportedMission());
    std::vector<EventKind> kinds;
    for (const TimelineEvent &event : tracker.timeline().events())
        if (event.kind != EventKind::PhaseChange && event.kind != EventKind::ModeAutonomous &&
            event.kind != EventKind::LinkSilent && event.kind != EventKind::LinkBack) // the script's pauses
            kinds.push_back(event.kind);
    const std::vector<EventKind> expected = {EventKind::MissionStart,     EventKind::GoalFound,
                                             EventKind::StartLine,        EventKind::SuppliesPickedUp,
                                             EventKind::SuppliesDropped,  EventKind::StartLine,
                                             EventKind::MissionEnd};
    EXPECT_EQ(kinds, expected);
    const auto &events = tracker.timeline().events();
    EXPECT_TRUE(std::is_sorted(events.begin(), events.end(),
                               [](const TimelineEvent &a, const TimelineEvent &b) { return a.timeUs < b.timeUs; }));
}

// Without tape messages the line is 200 mm past the start square's centre.
TEST(MissionTracker, WithoutTheTapeTheOdometryFromTheStartSquareTimesTheLine)
{
    EventScript s;
    s.at(1.0).phase(Phase::ENTER_MAZE, 17, 16);
    s.at(2.0).phase(Phase::SEARCH, 16, 16).at(4.0).goal(15, 16).phase(Phase::RETURN, 15, 16);
    s.at(6.0).position(16, 16).phase(Phase::GRAB_PACKAGE, 16, 16);
    s.at(6.0).odometry(0); // the turn's last relay: rotation only
    for (int i = 1; i <= 8; ++i)
        s.at(6.0 + 0.2 * i).odometry(60); // 300 mm/s
    s.at(9.0).phase(Phase::NAVIGATE_TO_GOAL, 17, 16);
    const MissionTracker tracker = track(s, false);
    const Mission &m = tracker.missions().front();
    // 180 mm at 6.6 s, 240 mm at 6.8 s: 200 mm at 6.6 + 20/60 x 0.2 s.
    ASSERT_TRUE(m.mappingEndUs);
    EXPECT_EQ(*m.mappingEndUs, us(6.6) + 66667);
    EXPECT_EQ(tracker.resultOf(m), MissionResult::Running); // the stream ends here
}

TEST(MissionTracker, ACollisionAbortsTheMissionAndScoresFifteenMinutes)
{
    EventScript s;
    s.at(1.0).phase(Phase::ENTER_MAZE, 17, 16).at(2.0).phase(Phase::SEARCH, 16, 16);
    s.at(9.0).phase(Phase::ABORTED_COLLISION, 14, 16);
    const MissionTracker tracker = track(s);
    const Mission &m = tracker.missions().front();
    EXPECT_EQ(tracker.resultOf(m), MissionResult::Aborted);
    EXPECT_EQ(m.collisions, 1);
    EXPECT_EQ(m.abortedAs, Phase::ABORTED_COLLISION);
    EXPECT_DOUBLE_EQ(tracker.scoreOf(m).totalS, 900.0);
    const MissionStatus status = tracker.status(us(20.0));
    EXPECT_NEAR(*status.clockS, 8.0, 1e-9) << "the clock stops at the abort";
    EXPECT_FALSE(status.mappingRunning);
    const auto &events = tracker.timeline().events();
    EXPECT_TRUE(std::any_of(events.begin(), events.end(),
                            [](const TimelineEvent &e) { return e.kind == EventKind::Collision; }));
}

TEST(MissionTracker, TheLiveClockRunsWithTheTimeItIsGiven)
{
    EventScript s;
    s.at(1.0).phase(Phase::ENTER_MAZE, 17, 16).at(2.0).phase(Phase::SEARCH, 16, 16);
    const MissionTracker tracker = track(s, false);
    const MissionStatus at5 = tracker.status(us(5.0));
    EXPECT_NEAR(*at5.clockS, 4.0, 1e-9);
    EXPECT_TRUE(at5.mappingRunning);
    EXPECT_NEAR(*at5.mappingS, 4.0, 1e-9);
    EXPECT_FALSE(at5.rescueS);
    EXPECT_EQ(at5.result, MissionResult::Running);
    EXPECT_DOUBLE_EQ(at5.score.totalS, 900.0); // not finished: nothing better yet
    EXPECT_NEAR(*tracker.status().clockS, 1.0, 1e-9) << "without a time: the latest event's";
}

TEST(MissionTracker, TheFirstReportedPhaseOverridesTheInference)
{
    EventScript s;
    s.at(1.0).autonomous().at(1.2).odometry(5).at(2.0).position(16, 16);
    s.at(2.5).phase(Phase::SEARCH, 16, 16).at(3.0).goal(15, 16);
    const MissionTracker tracker = track(s, false);
    EXPECT_EQ(tracker.phaseSource(), PhaseSource::Reported);
    EXPECT_EQ(tracker.phase(), Phase::SEARCH) << "the goal alone no longer means return";
    ASSERT_EQ(tracker.missions().size(), 1u);
    EXPECT_EQ(tracker.missions().front().startUs, us(1.0)) << "the inferred start stays";
}

TEST(MissionTracker, SilenceOnTheLinkIsOnTheTimeline)
{
    EventScript s;
    s.at(1.0).odometry(1).at(1.2).odometry(1).at(4.7).odometry(1);
    const MissionTracker tracker = track(s);
    const auto &events = tracker.timeline().events();
    ASSERT_EQ(events.size(), 2u);
    EXPECT_EQ(events[0].kind, EventKind::LinkSilent);
    EXPECT_EQ(events[0].timeUs, us(1.2));
    EXPECT_EQ(events[0].text, "nothing received for 3.5 s");
    EXPECT_EQ(events[1].kind, EventKind::LinkBack);
    EXPECT_EQ(events[1].timeUs, us(4.7));
}

TEST(MissionTracker, BurstsOfDecoderErrorsAreOneEventWithACount)
{
    EventScript s;
    for (int i = 0; i < 50; ++i)
        s.at(1.0 + 0.01 * i).decoderError();
    s.at(3.0).decoderError();
    const MissionTracker tracker = track(s);
    const auto &events = tracker.timeline().events();
    ASSERT_EQ(events.size(), 2u);
    EXPECT_EQ(events[0].count, 50);
    EXPECT_EQ(events[1].count, 1);
}

// The script's events up to `seconds`: the tracker as it stands live then.
MissionTracker trackUntil(const EventScript &script, double seconds)
{
    MissionTracker tracker;
    for (const ronny::recording::TimedEvent &event : script.events())
        if (event.timeUs <= us(seconds))
            tracker.apply(event);
    return tracker;
}

// The score "if it ended now", counted by the rules (mapping + 3 x rescue,
// the 30 s bonus once the package was picked up autonomously), by hand from
// the script's times: the start at 1.0 s, the mapping line at 20.75 s, the
// pick-up at 25.0 s.
TEST(MissionTracker, TheScoreSoFarCountsTheTimesAsTheyStand)
{
    const EventScript script = reportedMission();
    EXPECT_FALSE(trackUntil(script, 0.5).status(us(0.5)).scoreSoFarS) << "before the start button";

    const MissionStatus mapping = trackUntil(script, 10.0).status(us(10.0));
    ASSERT_TRUE(mapping.scoreSoFarS);
    EXPECT_NEAR(*mapping.scoreSoFarS, 9.0, 1e-9); // 9 s of mapping, no rescue, no bonus yet
    EXPECT_DOUBLE_EQ(mapping.score.totalS, 900.0) << "the heat's own score stays unfinished";

    const MissionStatus beforePickUp = trackUntil(script, 24.0).status(us(24.0));
    ASSERT_TRUE(beforePickUp.scoreSoFarS);
    EXPECT_NEAR(*beforePickUp.scoreSoFarS, 19.75 + 3 * 3.25, 1e-9); // 29.5

    const MissionStatus rescue = trackUntil(script, 26.0).status(us(26.0));
    ASSERT_TRUE(rescue.scoreSoFarS);
    EXPECT_NEAR(*rescue.scoreSoFarS, 19.75 + 3 * 5.25 - 30.0, 1e-9); // 5.5

    const MissionTracker done = track(script);
    ASSERT_TRUE(done.status().scoreSoFarS);
    EXPECT_NEAR(*done.status().scoreSoFarS, 19.75 + 3 * 12.0675 - 30.0, 1e-9) << "the final score";
}

TEST(MissionTracker, TheScoreSoFarIsFifteenMinutesOverTheLimitAndAfterAnAbort)
{
    EventScript s;
    s.at(1.0).phase(Phase::ENTER_MAZE, 17, 16).at(2.0).phase(Phase::SEARCH, 16, 16);
    const MissionTracker running = track(s, false);
    EXPECT_NEAR(*running.status(us(300.0)).scoreSoFarS, 299.0, 1e-9);
    EXPECT_DOUBLE_EQ(*running.status(us(302.0)).scoreSoFarS, 900.0) << "over 5 minutes";
    s.at(9.0).phase(Phase::ABORTED_COLLISION, 14, 16);
    EXPECT_DOUBLE_EQ(*track(s).status(us(20.0)).scoreSoFarS, 900.0);
}

} // namespace

TEST(MissionTracker, ReadingsTheRobotCouldNotUseAreOnTheTimelineByName)
{
    EventScript s;
    s.at(1.0).phase(Phase::ENTER_MAZE, 17, 16).at(2.0).phase(Phase::SEARCH, 16, 16);
    s.at(3.0).implausibleReadings(0x13); // bits 0, 1, 4 (firmware/core/control/control_readings.h)
    const MissionTracker tracker = track(s);
    const auto &events = tracker.timeline().events();
    const auto found = std::find_if(events.begin(), events.end(),
                                    [](const TimelineEvent &e) { return e.kind == EventKind::ImplausibleReadings; });
    ASSERT_NE(found, events.end());
    EXPECT_EQ(found->text, "implausible IR readings, not used: left_rear, left_front, front");
    EXPECT_EQ(found->timeUs, us(3.0));
}

TEST(MissionTracker, ABlankCalibrationAndARefusedWriteAreOnTheTimeline)
{
    EventScript s;
    // Power-on of a robot with an erased sensor EEPROM; a request's ok read-backs; a write out of range.
    s.at(0.5).calibration(false, RONNY_CALIBRATION_BLANK, RONNY_CALIBRATION_BLOCK_FIELD, RONNY_SENSOR_CAL_COUNT);
    s.at(0.6).calibration(true, RONNY_CALIBRATION_OK, RONNY_CALIBRATION_BLOCK_FIELD, RONNY_CONTROL_CAL_COUNT);
    s.at(0.6).calibration(true, RONNY_CALIBRATION_OK, RONNY_CONTROL_CAL_MOTOR_TRIM, 4);
    s.at(0.7).calibration(true, RONNY_CALIBRATION_REJECTED, RONNY_CONTROL_CAL_START_PRESSED_LEVEL, 0);
    const MissionTracker tracker = track(s, false);
    std::vector<std::string> texts;
    for (const TimelineEvent &e : tracker.timeline().events())
        if (e.kind == EventKind::Calibration)
            texts.push_back(e.text);
    const std::vector<std::string> expected = {"sensor unit calibration blank, using the defaults",
                                               "control unit calibration: start_pressed_level rejected (out of range), in use 0"};
    EXPECT_EQ(texts, expected);
}
