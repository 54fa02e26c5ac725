// The mission model in the station's models: fed by StationModels::apply
// like every model, one change signal per batch, suspect frames on its
// timeline only, a replay's rewind keeping the judge's inputs and a new
// session forgetting them.
#include <gtest/gtest.h>

#include <QSignalSpy>

#include "model/station_models.hpp"
#include "tests/support/robot_frames.hpp"
#include "tests/support/timed_events.hpp"

using namespace ronny;
using namespace ronny::model;
using ronny::test::decodedEvents;
using ronny::test::packedFrame;
using ronny::test::positionFrame;
using ronny::test::received;

namespace {

QByteArray phaseFrame(ronny_mission_phase phase, int x, int y)
{
    return packedFrame([&](uint8_t *buffer, size_t cap) {
        return ronny_pack_mission_phase(buffer, cap, static_cast<uint8_t>(phase), static_cast<uint8_t>(x),
                                        static_cast<uint8_t>(y));
    });
}

void applyAt(StationModels &models, const QByteArray &bytes, double seconds)
{
    models.apply(received(decodedEvents(bytes), static_cast<uint64_t>(seconds * 1e6)));
}

TEST(MissionModel, FollowsTheRobotsPhasesOneSignalPerBatch)
{
    StationModels models;
    QSignalSpy changed(&models.mission(), &MissionModel::changed);
    applyAt(models, phaseFrame(RONNY_PHASE_ENTER_MAZE, 17, 16), 1.0);
    applyAt(models, positionFrame(16, 16) + phaseFrame(RONNY_PHASE_SEARCH, 16, 16), 2.5);
    EXPECT_EQ(changed.count(), 2);
    const mission::MissionStatus status = models.mission().status();
    EXPECT_EQ(status.phase, mission::Phase::SEARCH);
    EXPECT_EQ(status.source, mission::PhaseSource::Reported);
    ASSERT_TRUE(status.clockS);
    EXPECT_DOUBLE_EQ(*status.clockS, 1.5);
    EXPECT_TRUE(status.mappingRunning);
    EXPECT_DOUBLE_EQ(*models.mission().status(4'000'000).clockS, 3.0) << "a later time runs the clock on";
}

// A position two squares from the last one half a second later is suspect
// (plausibility_check.hpp): it goes to the timeline, not into the mission.
TEST(MissionModel, ASuspectFrameIsOnTheTimelineAndChangesNothing)
{
    StationModels models;
    applyAt(models, phaseFrame(RONNY_PHASE_NAVIGATE_TO_GOAL, 17, 16), 1.0);
    applyAt(models, positionFrame(16, 16), 2.0);
    applyAt(models, positionFrame(9, 16), 2.5);
    const auto &events = models.mission().timeline().events();
    ASSERT_FALSE(events.empty());
    EXPECT_EQ(events.back().kind, mission::EventKind::SuspectFrames);
    const mission::Mission *mission = models.mission().tracker().currentMission();
    ASSERT_TRUE(mission);
    EXPECT_EQ(mission->rescuePath.back(), (mission::Square{16, 16}));
}

TEST(MissionModel, ARewindKeepsTheJudgesInputsANewSessionForgetsThem)
{
    StationModels models;
    mission::JudgeInputs judge;
    judge.manualCorrections = 2;
    models.mission().setJudgeInputs(judge);
    applyAt(models, phaseFrame(RONNY_PHASE_ENTER_MAZE, 17, 16), 1.0);
    QSignalSpy timeline(&models.mission(), &MissionModel::timelineChanged);
    models.clear();
    EXPECT_EQ(timeline.count(), 1);
    EXPECT_FALSE(models.mission().tracker().currentMission());
    EXPECT_EQ(models.mission().tracker().judgeInputs().manualCorrections, 2);
    models.startSession(false);
    EXPECT_EQ(models.mission().tracker().judgeInputs().manualCorrections, 0);
}

TEST(MissionModel, SaysOnceWhenTheMissionEnded)
{
    StationModels models;
    QSignalSpy ended(&models.mission(), &MissionModel::missionEnded);
    applyAt(models, phaseFrame(RONNY_PHASE_ENTER_MAZE, 17, 16), 1.0);
    applyAt(models, positionFrame(16, 16) + phaseFrame(RONNY_PHASE_SEARCH, 16, 16), 2.0);
    EXPECT_EQ(ended.count(), 0);
    applyAt(models, phaseFrame(RONNY_PHASE_ABORTED_MANUAL_SWITCH, 16, 16), 3.0);
    EXPECT_EQ(ended.count(), 1);
    EXPECT_EQ(models.mission().status().result, mission::MissionResult::Aborted);
    applyAt(models, positionFrame(16, 16), 3.2);
    EXPECT_EQ(ended.count(), 1) << "once per mission";
    applyAt(models, phaseFrame(RONNY_PHASE_ENTER_MAZE, 17, 16), 5.0);
    applyAt(models, phaseFrame(RONNY_PHASE_ABORTED_STALL, 17, 16), 6.0);
    EXPECT_EQ(ended.count(), 2) << "the next mission of the session";
    EXPECT_EQ(models.mission().tracker().missions().size(), 2u);
}

} // namespace
