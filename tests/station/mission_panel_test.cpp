// The mission panel through a whole simulated mission, then its recording
// replayed. The strip in the window's top panel: the phase follows the robot from "waiting for the start" to
// "done", the clock runs from the start button, the score runs while the
// mission does ("... so far") and ends as the competition's rules count it
// (mapping + 3 x rescue - the pick-up bonus, every time the strip shows),
// and the link says "live" while the simulator runs and "no link" once it
// is closed. The strip stays inside the window and no value is cut.
//
// The event list: live, the session's mission timeline as it grows; in the
// replay of the session's own recording file, the whole recording's events,
// the same as the seek bar's marks; a click on an event moves the replay
// there, and the strip shows the mission as it stood then.
#include <QLabel>
#include <QRegularExpression>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QTest>
#include <gtest/gtest.h>

#include "link/sim_link.hpp"
#include "mission/score.hpp"
#include "station/main_window.hpp"
#include "tests/support/event_loop.hpp"
#include "tests/support/scanned_replay.hpp"
#include "tests/support/temporary_settings.hpp"
#include "tests/support/window_checks.hpp"

using namespace ronny;
using namespace ronny::station;
using namespace ronny::test;
using Field = ronny::widgets::MissionStrip::Field;

namespace {
// "41.2 s", "41.2 s so far": the seconds of a strip text (empty: none).
std::optional<double> stripSeconds(const QString &text)
{
    static const QRegularExpression seconds(QStringLiteral("^(-?[0-9]+(\\.[0-9]+)?) s"));
    const QRegularExpressionMatch match = seconds.match(text);
    if (!match.hasMatch()) {
        return std::nullopt;
    }
    return match.captured(1).toDouble();
}

// Every value of the strip as wide as its text needs.
void expectNoValueCut(const widgets::MissionStrip &strip)
{
    for (int field = 0; field < widgets::MissionStrip::kFieldCount; ++field) {
        const QLabel *value = strip.valueLabel(static_cast<Field>(field));
        EXPECT_GE(value->width(), value->minimumSizeHint().width()) << value->text().toStdString();
    }
}
} // namespace

TEST(MissionPanel, FollowsASimulatedMissionAndItsReplay)
{
    TemporarySettings settings;
    QTemporaryDir sessions;
    MainWindow window(settings.settings());
    window.session().setRecordingDirectory(sessions.path());
    QSignalSpy recording(&window.session(), &session::Session::recordingStarted);
    window.resize(1024, 600);
    window.show();
    widgets::MissionStrip &strip = *window.missionStrip();
    EXPECT_EQ(strip.valueText(Field::Link), QStringLiteral("no link"));
    EXPECT_EQ(strip.valueText(Field::Phase), QStringLiteral("no mission yet"));
    EXPECT_EQ(strip.valueText(Field::Score), QStringLiteral("-"));

    ASSERT_TRUE(window.session().openSimulation(QStringLiteral(RONNY_TEST_MAZE_DIR "/01-straight.txt")));
    auto *sim = qobject_cast<link::SimLink *>(window.session().link());
    ASSERT_NE(sim, nullptr);
    ASSERT_TRUE(waitUntil([&] { return strip.valueText(Field::Link) == QLatin1String("live"); }, 5000))
        << strip.valueText(Field::Link).toStdString();
    sim->setSpeed(20);
    window.startSimulatedMission();

    // Under way: the clock runs, the score is the score if it ended now.
    ASSERT_TRUE(waitUntil([&] { return strip.valueText(Field::Score).endsWith(QLatin1String("so far")); }, 20000))
        << strip.valueText(Field::Score).toStdString();
    const std::optional<double> earlyClock = stripSeconds(strip.valueText(Field::Clock).section(u':', 1));
    ASSERT_TRUE(waitUntil([&] { return strip.valueText(Field::Phase) == QLatin1String("searching"); }, 20000))
        << strip.valueText(Field::Phase).toStdString();
    EXPECT_TRUE(fullyShown(&strip, &window, "the mission strip"));
    expectNoValueCut(strip);

    ASSERT_TRUE(waitUntil([&] { return sim->missionStopped(); }, 120000)) << sim->missionState().toStdString();
    ASSERT_TRUE(waitUntil([&] { return strip.valueText(Field::Phase) == QLatin1String("done"); }, 5000))
        << strip.valueText(Field::Phase).toStdString();
    EXPECT_EQ(sim->missionState(), QStringLiteral("done")) << "the simulator's own state";

    // The end: the competition's score of the strip's own times.
    const std::optional<double> mapping = stripSeconds(strip.valueText(Field::Mapping));
    const std::optional<double> rescue = stripSeconds(strip.valueText(Field::Rescue));
    const std::optional<double> score = stripSeconds(strip.valueText(Field::Score));
    ASSERT_TRUE(mapping && rescue && score) << strip.valueText(Field::Mapping).toStdString() << " / "
                                            << strip.valueText(Field::Rescue).toStdString() << " / "
                                            << strip.valueText(Field::Score).toStdString();
    EXPECT_FALSE(strip.valueText(Field::Score).contains(QLatin1String("so far")));
    EXPECT_FALSE(strip.valueText(Field::Mapping).contains(QLatin1String("so far")));
    // The robot picked the supplies up itself: the bonus counts (shown to a
    // tenth, so each time is off by up to 0.05 s).
    EXPECT_EQ(strip.valueText(Field::Supplies), QStringLiteral("delivered"));
    EXPECT_NEAR(*score, *mapping + 3 * *rescue - mission::kAutonomousPickupBonusS, 0.05 * 4 + 1e-9);
    EXPECT_GT(*mapping, 0.0); // session time: the simulator runs 20 times faster than real time here
    EXPECT_EQ(strip.valueText(Field::Goal), QStringLiteral("yes"));
    const QString clock = strip.valueText(Field::Clock);
    EXPECT_TRUE(clock.contains(u':')) << clock.toStdString();
    EXPECT_TRUE(!earlyClock || *earlyClock >= 0.0);
    expectNoValueCut(strip);
    std::printf("strip at the end: %s, clock %s, mapping %s, rescue %s, score %s\n",
                strip.valueText(Field::Phase).toUtf8().constData(), clock.toUtf8().constData(),
                strip.valueText(Field::Mapping).toUtf8().constData(),
                strip.valueText(Field::Rescue).toUtf8().constData(), strip.valueText(Field::Score).toUtf8().constData());

    // The live event list: the mission's timeline, in time order.
    const widgets::EventTimelineView &events = *window.eventList();
    const mission::Timeline &live = window.session().models().mission().timeline();
    EXPECT_EQ(static_cast<std::size_t>(events.eventCount()), live.events().size());
    const auto rowOf = [&events](const QString &text) {
        for (int row = 0; row < events.eventCount(); ++row) {
            if (events.eventText(row).contains(text)) {
                return row;
            }
        }
        return -1;
    };
    EXPECT_GE(rowOf(QStringLiteral("goal found")), 0);
    for (int row = 1; row < events.eventCount(); ++row) {
        EXPECT_LE(events.eventTimeUs(row - 1), events.eventTimeUs(row)) << row;
    }

    window.session().close();
    ASSERT_TRUE(waitUntil([&] { return strip.valueText(Field::Link) == QLatin1String("no link"); }, 5000))
        << strip.valueText(Field::Link).toStdString();
    EXPECT_EQ(strip.valueText(Field::Phase), QStringLiteral("done")) << "the last mission stays shown";

    // The replay of the session's own file.
    ASSERT_EQ(recording.count(), 1);
    const QString file = recording.first().first().toString();
    ASSERT_TRUE(openScannedReplay(window.session(), file));
    link::ReplayLink *replay = window.session().replay();
    ASSERT_NE(replay, nullptr);
    ASSERT_TRUE(waitUntil([&] { return events.eventCount() > 0; }, 5000));
    EXPECT_EQ(strip.valueText(Field::Link), QStringLiteral("replay"));
    // The marks are the listed events.
    std::vector<uint64_t> listed, marked;
    for (int row = 0; row < events.eventCount(); ++row) {
        listed.push_back(events.eventTimeUs(row));
    }
    for (const link::ReplayMark &mark : window.replayControls()->slider()->marks()) {
        marked.push_back(mark.timeUs);
    }
    EXPECT_EQ(listed, marked);
    EXPECT_GE(listed.size(), 8u) << "start, the phases, the goal, the supplies, the start line, the end";

    // A click on "goal found" goes there: the goal is found, the supplies
    // are not yet picked up, the score runs.
    const int goalRow = rowOf(QStringLiteral("goal found"));
    ASSERT_GE(goalRow, 0);
    auto &list = const_cast<widgets::EventTimelineView &>(events);
    window.dock(QStringLiteral("events"))->show();
    station::showDockTab(window, window.dock(QStringLiteral("events")));
    spin(50);
    list.scrollToItem(list.topLevelItem(goalRow));
    const QRect goalRect = list.visualItemRect(list.topLevelItem(goalRow));
    ASSERT_FALSE(goalRect.isEmpty());
    QTest::mouseClick(list.viewport(), Qt::LeftButton, {}, goalRect.center());
    const uint64_t goalUs = events.eventTimeUs(goalRow);
    ASSERT_TRUE(waitUntil([&] { return replay->positionUs() == goalUs; }, 10000))
        << replay->positionUs() << " for " << goalUs;
    ASSERT_TRUE(waitUntil([&] { return strip.valueText(Field::Goal) == QLatin1String("yes"); }, 5000));
    EXPECT_EQ(strip.valueText(Field::Supplies), QStringLiteral("no"));
    EXPECT_TRUE(strip.valueText(Field::Score).endsWith(QLatin1String("so far")))
        << strip.valueText(Field::Score).toStdString();
    // The latest event passed is the goal's (or one at the same instant).
    ASSERT_GE(events.currentRow(), goalRow);
    EXPECT_EQ(events.eventTimeUs(events.currentRow()), goalUs);

    // And back to the mission's start: the goal not yet found.
    const int startRow = rowOf(QStringLiteral("start"));
    ASSERT_GE(startRow, 0);
    ASSERT_LT(startRow, goalRow);
    list.scrollToItem(list.topLevelItem(startRow));
    QTest::mouseClick(list.viewport(), Qt::LeftButton, {},
                      list.visualItemRect(list.topLevelItem(startRow)).center());
    const uint64_t startUs = events.eventTimeUs(startRow);
    ASSERT_TRUE(waitUntil([&] { return replay->positionUs() == startUs; }, 10000))
        << replay->positionUs() << " for " << startUs;
    ASSERT_TRUE(waitUntil([&] { return strip.valueText(Field::Goal) == QLatin1String("no"); }, 5000));
    std::printf("replay of %d events, %zu marks; clicked %s at %.1f s and %s at %.1f s\n", events.eventCount(),
                marked.size(), events.eventText(goalRow).toUtf8().constData(), goalUs / 1e6,
                events.eventText(startRow).toUtf8().constData(), startUs / 1e6);
}
