// The tuning panel's log: what was sent and what the robot reported, as the
// model keeps it (its newest entries when there are more than it keeps),
// appended as reports come and emptied with the model.
#include <gtest/gtest.h>

#include "model/regulator_tuning.hpp"
#include "tests/support/robot_frames.hpp"
#include "tests/support/timed_events.hpp"
#include "widgets/tuning_panel.hpp"

using namespace ronny::model;
using namespace ronny::test;
using namespace ronny::widgets;

namespace {
// `count` reports of the robot's settings, one a millisecond from `firstMs`,
// KP byte 0, 1, 2, ... (modulo 256) so that each entry is told apart.
std::vector<ronny::recording::TimedEvent> reports(int firstMs, int count)
{
    std::vector<ronny::recording::TimedEvent> events;
    for (int i = 0; i < count; ++i) {
        const auto kp = static_cast<uint8_t>(firstMs + i);
        const QByteArray frame =
            packedFrame([kp](uint8_t *b, size_t c) { return ronny_pack_regulator_settings(b, c, kp, 145, 0); });
        for (auto &event : received(decodedEvents(frame), static_cast<uint64_t>(firstMs + i) * 1000)) {
            events.push_back(std::move(event));
        }
    }
    return events;
}

QString shownLog(const RegulatorTuning &tuning) { return tuning.log().join(QLatin1Char('\n')); }
} // namespace

TEST(TuningPanel, TheLogShowsWhatTheModelKeepsAsReportsComeAndGo)
{
    RegulatorTuning tuning;
    TuningPanel panel(TuningValues{});
    tuning.apply(reports(0, 2));
    panel.followRobot(tuning);
    EXPECT_EQ(panel.logText(), shownLog(tuning));
    tuning.apply(reports(2, 1));
    tuning.apply(reports(3, 3));
    ASSERT_EQ(tuning.log().size(), 6);
    EXPECT_EQ(panel.logText(), shownLog(tuning));

    // More than the log keeps, in one batch and then a few at a time: the
    // oldest go from the panel as from the model.
    tuning.apply(reports(6, RegulatorTuning::kMaxLogEntries + 20));
    tuning.apply(reports(526, 7));
    ASSERT_EQ(tuning.log().size(), RegulatorTuning::kMaxLogEntries);
    EXPECT_EQ(tuning.loggedCount(), 533);
    EXPECT_EQ(panel.logText(), shownLog(tuning));
    EXPECT_TRUE(panel.logText().startsWith(QStringLiteral("0.033 s robot reports KP ")));

    tuning.clear();
    EXPECT_EQ(tuning.loggedCount(), 0);
    EXPECT_TRUE(panel.logText().isEmpty());
    tuning.apply(reports(900, 1));
    EXPECT_EQ(panel.logText(), shownLog(tuning));
    EXPECT_EQ(panel.logText().count(QLatin1Char('\n')), 0);
}
