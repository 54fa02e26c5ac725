// Round trip: a mission of the simulated robot, recorded by the station, then
// replayed, shows the same final models and the same decoded messages.
#include <QTemporaryDir>
#include <gtest/gtest.h>

#include "link/replay_link.hpp"
#include "link/sim_link.hpp"
#include "model_snapshot.hpp"
#include "station/main_window.hpp"
#include "station_test_support.hpp"

using namespace ronny::station;
using namespace ronny::link;
using namespace ronny::model;
using namespace ronny::widgets;
using namespace ronny::station::test;

TEST(ReplayRoundTrip, ARecordedSimulatedMissionReplaysToTheSameModelsAndMessages)
{
    QTemporaryDir sessions;
    ASSERT_TRUE(sessions.isValid());
    TemporarySettings settings;
    std::string liveState;
    std::vector<ronny::Event> liveEvents;
    QString recorded;
    {
        MainWindow live(settings.settings());
        live.setRecordingDirectory(sessions.path());
        ASSERT_TRUE(live.openSimulation(QStringLiteral(RONNY_TEST_MAZE_DIR "/06-loop.txt")));
        auto *sim = qobject_cast<SimLink *>(live.link());
        ASSERT_NE(sim, nullptr);
        QObject::connect(sim, &Link::batchReceived, [&](const DecodedBatch &batch) {
            liveEvents.insert(liveEvents.end(), batch.events.begin(), batch.events.end());
        });
        sim->setSpeed(40);
        live.startSimulatedMission();
        ASSERT_TRUE(waitUntil([&] { return sim->missionStopped(); }, 170000)) << sim->missionState().toStdString();
        // Stop the robot on the link thread; its "closed" report comes back
        // after every batch sent before it, so the models have seen all
        // that was recorded.
        sim->close();
        ASSERT_TRUE(waitUntil([&] { return sim->state() == LinkState::Closed; }));
        recorded = live.recordingPath();
        liveState = snapshotOf(live.models());
        live.closeLink();
    }
    ASSERT_FALSE(recorded.isEmpty());
    ASSERT_GT(liveEvents.size(), 100u);

    MainWindow replayed(settings.settings());
    ASSERT_TRUE(replayed.openReplay(recorded));
    std::vector<ronny::Event> replayedEvents;
    QObject::connect(replayed.replay(), &Link::batchReceived, [&](const DecodedBatch &batch) {
        replayedEvents.insert(replayedEvents.end(), batch.events.begin(), batch.events.end());
    });
    EXPECT_EQ(replayed.replay()->timeline().header().link, "simulator");
    EXPECT_TRUE(replayed.replay()->timeline().damage().empty());
    replayed.replay()->jumpToEnd();
    EXPECT_EQ(snapshotOf(replayed.models()), liveState);
    EXPECT_EQ(jsonLinesOf(replayedEvents), jsonLinesOf(liveEvents));
}
