// The robot's regulator settings from what crossed the link.
#include <gtest/gtest.h>

#include "model/regulator_tuning.hpp"
#include "tests/support/robot_frames.hpp"
#include "tests/support/timed_events.hpp"

using namespace ronny::model;
using namespace ronny::test;
using ronny::recording::Direction;

namespace {
std::vector<ronny::recording::TimedEvent> at(Direction direction, uint64_t timeUs, const QByteArray &bytes)
{
    auto events = received(decodedEvents(bytes), timeUs);
    for (auto &event : events) {
        event.direction = direction;
    }
    return events;
}
} // namespace

TEST(RegulatorTuning, WithoutAReportTheValueIsUnknownWithTheLastSent)
{
    RegulatorTuning tuning;
    EXPECT_EQ(tuning.describe(TuningValue::Kp), QStringLiteral("unknown"));
    tuning.apply(at(Direction::Sent, 1200000, packedFrame([](uint8_t *b, size_t c) { return ronny_pack_set_kp(b, c, 101); })));
    EXPECT_TRUE(tuning.awaitingConfirmation(TuningValue::Kp));
    EXPECT_EQ(tuning.describe(TuningValue::Kp), QStringLiteral("3232 (sent, not yet confirmed)"));
    EXPECT_EQ(tuning.describe(TuningValue::Kd), QStringLiteral("unknown"));
    // A report of another robot's settings received (echoed) is not the robot's.
    tuning.apply(at(Direction::Sent, 1300000,
                    packedFrame([](uint8_t *b, size_t c) { return ronny_pack_regulator_settings(b, c, 1, 1, 1); })));
    EXPECT_FALSE(tuning.reported(TuningValue::Kp));
}

TEST(RegulatorTuning, AReportConfirmsWhatWasSentAndIsLogged)
{
    RegulatorTuning tuning;
    tuning.apply(at(Direction::Received, 500000,
                    packedFrame([](uint8_t *b, size_t c) { return ronny_pack_regulator_settings(b, c, 100, 145, 0); })));
    EXPECT_EQ(tuning.describe(TuningValue::Kd), QStringLiteral("4640"));
    tuning.apply(at(Direction::Sent, 2000000,
                    packedFrame([](uint8_t *b, size_t c) { return ronny_pack_set_motor_trim(b, c, -7); })));
    EXPECT_EQ(tuning.describe(TuningValue::Trim), QStringLiteral("-7 (sent, not yet confirmed; robot reported 0)"));
    EXPECT_EQ(tuning.describe(TuningValue::Kp), QStringLiteral("3200"));
    tuning.apply(at(Direction::Received, 2010000,
                    packedFrame([](uint8_t *b, size_t c) { return ronny_pack_regulator_settings(b, c, 100, 145, -7); })));
    EXPECT_EQ(tuning.describe(TuningValue::Trim), QStringLiteral("-7"));
    EXPECT_FALSE(tuning.awaitingConfirmation(TuningValue::Trim));
    ASSERT_EQ(tuning.log().size(), 3);
    EXPECT_EQ(tuning.log()[1], QStringLiteral("2.000 s sent trim -7"));
    tuning.clear();
    EXPECT_TRUE(tuning.log().isEmpty());
    EXPECT_EQ(tuning.describe(TuningValue::Trim), QStringLiteral("unknown"));
}

TEST(RegulatorTuning, SettingsRepeatedUnchangedAreLoggedOnceButAConfirmationAlways)
{
    RegulatorTuning tuning;
    const QByteArray report =
        packedFrame([](uint8_t *b, size_t c) { return ronny_pack_regulator_settings(b, c, 100, 145, 0); });
    // At power-on, to the station's request, and once more.
    for (uint64_t timeUs : {100000u, 200000u, 300000u}) {
        tuning.apply(at(Direction::Received, timeUs, report));
    }
    ASSERT_EQ(tuning.log().size(), 1) << tuning.log().join(QLatin1Char('\n')).toStdString();
    EXPECT_EQ(tuning.log()[0], QStringLiteral("0.100 s robot reports KP 3200, KD 4640, trim 0"));
    // The same KP sent again: its confirmation is news, though nothing changed.
    tuning.apply(at(Direction::Sent, 1000000, packedFrame([](uint8_t *b, size_t c) { return ronny_pack_set_kp(b, c, 100); })));
    tuning.apply(at(Direction::Received, 1010000, report));
    ASSERT_EQ(tuning.log().size(), 3);
    EXPECT_EQ(tuning.log()[2], QStringLiteral("1.010 s robot reports KP 3200, KD 4640, trim 0"));
    // A change reported unasked (the robot's own buttons) is news too.
    tuning.apply(at(Direction::Received, 2000000,
                    packedFrame([](uint8_t *b, size_t c) { return ronny_pack_regulator_settings(b, c, 101, 145, 0); })));
    EXPECT_EQ(tuning.log().size(), 4);
}
