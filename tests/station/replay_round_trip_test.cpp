// Round trip: a mission of the simulated robot, recorded by the station, then
// replayed, shows the same final models and the same decoded messages.
#include <QTemporaryDir>
#include <gtest/gtest.h>

#include "link/replay_link.hpp"
#include "link/sim_link.hpp"
#include "station/main_window.hpp"
#include "tests/support/event_loop.hpp"
#include "tests/support/model_snapshot.hpp"
#include "tests/support/scanned_replay.hpp"
#include "tests/support/temporary_settings.hpp"
#include "tests/support/timed_events.hpp"

using namespace ronny::link;
using namespace ronny::station;
using namespace ronny::test;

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
        live.session().setRecordingDirectory(sessions.path());
        ASSERT_TRUE(live.session().openSimulation(QStringLiteral(RONNY_TEST_MAZE_DIR "/06-loop.txt")));
        auto *sim = qobject_cast<SimLink *>(live.session().link());
        ASSERT_NE(sim, nullptr);
        QObject::connect(sim, &Link::batchDecoded, [&](const DecodedBatch &batch) {
            appendEvents(batch, ronny::recording::Direction::Received, liveEvents);
        });
        sim->setSpeed(40);
        live.startSimulatedMission();
        ASSERT_TRUE(waitUntil([&] { return sim->missionStopped(); }, 170000)) << sim->missionState().toStdString();
        // Stop the robot on the link thread; its "closed" report comes back
        // after every batch sent before it, so the models have seen all
        // that was recorded.
        sim->close();
        ASSERT_TRUE(waitUntil([&] { return sim->state() == LinkState::Closed; }));
        recorded = live.session().recordingPath();
        liveState = snapshotOf(live.session().models());
        live.session().close();
    }
    ASSERT_FALSE(recorded.isEmpty());
    ASSERT_GT(liveEvents.size(), 100u);

    MainWindow replayed(settings.settings());
    ASSERT_TRUE(openScannedReplay(replayed.session(), recorded));
    std::vector<ronny::Event> replayedEvents;
    QObject::connect(replayed.session().replay(), &Link::batchDecoded, [&](const DecodedBatch &batch) {
        appendEvents(batch, ronny::recording::Direction::Received, replayedEvents);
    });
    EXPECT_EQ(replayed.session().replay()->timeline().header().link, "simulator");
    EXPECT_TRUE(replayed.session().replay()->timeline().damage().empty());
    replayed.session().replay()->jumpToEnd();
    replayed.session().replay()->finishSeek();
    EXPECT_EQ(snapshotOf(replayed.session().models()), liveState);
    EXPECT_EQ(jsonLinesOf(replayedEvents), jsonLinesOf(liveEvents));
}
