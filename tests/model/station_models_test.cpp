// Decoded messages change the models (through the shared decoder, so what
// arrives is exactly what the library makes of the bytes).
#include <QSignalSpy>
#include <gtest/gtest.h>

#include "model/station_models.hpp"
#include "tests/support/robot_frames.hpp"
#include "tests/support/timed_events.hpp"

using namespace ronny::model;
using namespace ronny::test;

namespace {
void feed(StationModels &models, const QByteArray &bytes, ronny_dialect dialect = RONNY_DIALECT_STANDARD)
{
    models.apply(received(decodedEvents(bytes, dialect)));
}
} // namespace

TEST(StationModels, MapMessagesReachTheMap)
{
    StationModels models;
    feed(models, squareFrame(16, 16) + wallFrame(16, 15) + goalFrame(10, 12) + positionFrame(15, 16));
    EXPECT_EQ(models.map().cell(QPoint(16, 16)), CellState::Drivable);
    EXPECT_EQ(models.map().cell(QPoint(16, 15)), CellState::Wall);
    EXPECT_EQ(models.map().goal(), QPoint(10, 12));
    EXPECT_EQ(models.map().robot(), QPoint(15, 16));
    EXPECT_EQ(models.stats().totals().messages, 4);
}

TEST(StationModels, ModeMessages)
{
    StationModels models;
    EXPECT_EQ(models.robot().mode(), RobotMode::Unknown);
    feed(models, autonomousFrame());
    EXPECT_EQ(models.robot().mode(), RobotMode::Autonomous);
    feed(models, manualFrame());
    EXPECT_EQ(models.robot().mode(), RobotMode::Manual);
}

TEST(StationModels, SensorRelayAndOdometry)
{
    StationModels models;
    const uint16_t mm[RONNY_IR_COUNT] = {100, 120, RONNY_IR_BELOW_RANGE, RONNY_IR_ABOVE_RANGE, 500};
    feed(models, relayFrame(mm) + odometryFrame(20, 3) + odometryFrame(25, -1) + odometryFrame(-5, 0));
    ASSERT_TRUE(models.robot().distances().has_value());
    EXPECT_EQ((*models.robot().distances())[0], 100);
    EXPECT_EQ((*models.robot().distances())[4], 500);
    EXPECT_EQ(models.robot().totalDistanceMm(), 40);
    EXPECT_EQ(models.robot().totalRotationDeg(), 2);
}

TEST(StationModels, TheTwentyFifteenDialect)
{
    StationModels models;
    uint8_t buffer[RONNY_MAX_FRAME];
    QByteArray bytes;
    const uint16_t mm[RONNY_IR_COUNT] = {80, 90, 100, 110, 300};
    size_t n = ronny_pack_sensor_readings(buffer, sizeof buffer, mm);
    bytes.append(reinterpret_cast<const char *>(buffer), static_cast<qsizetype>(n));
    n = ronny_pack_odometry_2015(buffer, sizeof buffer, 100);
    bytes.append(reinterpret_cast<const char *>(buffer), static_cast<qsizetype>(n));
    n = ronny_pack_comm_error_report(buffer, sizeof buffer, 0x99);
    bytes.append(reinterpret_cast<const char *>(buffer), static_cast<qsizetype>(n));
    feed(models, bytes, RONNY_DIALECT_2015);
    EXPECT_EQ((*models.robot().distances())[4], 300);
    EXPECT_EQ(models.robot().totalDistanceMm(), 100);
    EXPECT_EQ(models.robot().busErrorReports(), 1);
    EXPECT_EQ(models.robot().lastUnknownBusHeader(), 0x99);
}

TEST(StationModels, TapeMessages)
{
    StationModels models;
    uint8_t buffer[RONNY_MAX_FRAME];
    QByteArray bytes;
    size_t n = ronny_pack_tape_found(buffer, sizeof buffer);
    bytes.append(reinterpret_cast<const char *>(buffer), static_cast<qsizetype>(n));
    n = ronny_pack_tape_reference(buffer, sizeof buffer, 77);
    bytes.append(reinterpret_cast<const char *>(buffer), static_cast<qsizetype>(n));
    feed(models, bytes);
    EXPECT_EQ(models.robot().tapeFoundCount(), 1);
    EXPECT_EQ(models.robot().tapeReference(), 77);
}

TEST(StationModels, DecoderErrorsAreCountedByKind)
{
    StationModels models;
    // 0x00 is no header; 0x30 with a coordinate of 200 is an invalid payload;
    // a lone 0x34 at the end is truncated.
    QByteArray bytes = QByteArray(1, '\x00') + squareFrame(1, 1);
    bytes += QByteArray::fromHex("30c801");
    ronny::Decoder decoder;
    std::vector<ronny::Event> events;
    const QByteArray tail = wallFrame(2, 2).left(1);
    bytes += tail;
    decoder.feed(reinterpret_cast<const uint8_t *>(bytes.constData()), static_cast<size_t>(bytes.size()), events);
    decoder.finish(events);
    models.apply(received(events));
    const auto &errors = models.stats().totals().errors;
    EXPECT_GE(errors[RONNY_ERROR_UNKNOWN_HEADER], 1);
    EXPECT_EQ(errors[RONNY_ERROR_INVALID_PAYLOAD], 1);
    EXPECT_EQ(errors[RONNY_ERROR_TRUNCATED], 1);
    EXPECT_EQ(models.map().cell(QPoint(1, 1)), CellState::Drivable);
}

TEST(StationModels, OneBatchSignalsOneChangePerModel)
{
    StationModels models;
    int mapChanges = 0;
    int robotChanges = 0;
    QObject::connect(&models.map(), &MapModel::changed, [&] { ++mapChanges; });
    QObject::connect(&models.robot(), &RobotState::changed, [&] { ++robotChanges; });
    feed(models, positionFrame(16, 16) + squareFrame(16, 16) + wallFrame(16, 15) + odometryFrame(5, 0) +
                     odometryFrame(5, 0) + odometryFrame(5, 0));
    EXPECT_EQ(mapChanges, 1);
    EXPECT_EQ(robotChanges, 1);
    EXPECT_EQ(models.robot().totalDistanceMm(), 15);
    feed(models, QByteArray()); // an empty batch changes nothing
    EXPECT_EQ(mapChanges, 1);
    EXPECT_EQ(robotChanges, 1);
}
