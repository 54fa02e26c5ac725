// Frames no robot can produce are suspect; every real reading is not. (The
// positions and odometry the pose estimate refuses: tests/pose.)
#include <gtest/gtest.h>

#include "model/plausibility_check.hpp"
#include "model/station_models.hpp"
#include "tests/support/robot_frames.hpp"
#include "tests/support/timed_events.hpp"

using namespace ronny::model;
using namespace ronny::test;

namespace {
ronny::Message messageOf(const QByteArray &frame)
{
    const auto events = decodedEvents(frame);
    EXPECT_EQ(events.size(), 1u);
    return events.front().message;
}

QString reasonFor(const PlausibilityCheck &check, const QByteArray &frame) { return check.suspectReason(messageOf(frame)); }
} // namespace

TEST(PlausibilityCheck, DistancesOutsideTheSensorsSpanAreSuspectRangeCodesAreNot)
{
    PlausibilityCheck check;
    const uint16_t real[RONNY_IR_COUNT] = {71, 304, RONNY_IR_BELOW_RANGE, RONNY_IR_ABOVE_RANGE, 891};
    EXPECT_TRUE(reasonFor(check, relayFrame(real)).isEmpty());
    const uint16_t corrupt[RONNY_IR_COUNT] = {100, 100, 100, 100, 45056};
    const QString reason = reasonFor(check, relayFrame(corrupt));
    EXPECT_TRUE(reason.contains(QStringLiteral("front 45056 mm"))) << reason.toStdString();
    const uint16_t tooNear[RONNY_IR_COUNT] = {70, 100, 100, 100, 400};
    EXPECT_FALSE(reasonFor(check, relayFrame(tooNear)).isEmpty());
}

TEST(StationModels, SuspectFramesAreCountedMarkedAndChangeNothingElse)
{
    StationModels models;
    const uint16_t real[RONNY_IR_COUNT] = {100, 110, 120, 130, 400};
    const uint16_t corrupt[RONNY_IR_COUNT] = {100, 110, 120, 130, 45056};
    models.apply(received(decodedEvents(positionFrame(16, 16) + relayFrame(real) + odometryFrame(5, 0))));
    models.apply(received(decodedEvents(relayFrame(corrupt) + odometryFrame(-120, 0) + positionFrame(2, 2))));
    EXPECT_EQ(models.stats().totals().suspect, 2);
    EXPECT_EQ(models.stats().totals().messages, 6);
    EXPECT_EQ((*models.robot().distances())[RONNY_IR_FRONT], 400);
    EXPECT_EQ(models.map().robot(), QPoint(16, 16));
    for (const QPointF &point : models.history().series(RONNY_IR_FRONT)) {
        EXPECT_LE(point.y(), 891);
    }
    ASSERT_EQ(models.log().rowCount(), 6); // the log shows every frame
    EXPECT_TRUE(models.log().suspectReason(2).isEmpty());
    EXPECT_TRUE(models.log().suspectReason(4).isEmpty());
    for (int row : {3, 5}) {
        EXPECT_FALSE(models.log().data(models.log().index(row, 0), ProtocolLog::SuspectRole).toString().isEmpty());
        EXPECT_TRUE(models.log().data(models.log().index(row, ProtocolLog::FieldsColumn), Qt::DisplayRole)
                        .toString()
                        .contains(QStringLiteral("suspect")));
    }
}
