// The five IR sensors' readings in words.
#include <gtest/gtest.h>

#include "model/ir_sensors.hpp"

using namespace ronny::model;

TEST(IrSensors, OutOfRangeReadsInWordsNeverAsZeroOr65535)
{
    EXPECT_EQ(formatIrReading(RONNY_IR_LEFT_REAR, 123), QStringLiteral("123 mm"));
    EXPECT_EQ(formatIrReading(RONNY_IR_LEFT_FRONT, RONNY_IR_BELOW_RANGE), QStringLiteral("below range (< 71 mm)"));
    EXPECT_EQ(formatIrReading(RONNY_IR_RIGHT_REAR, RONNY_IR_ABOVE_RANGE), QStringLiteral("above range (> 304 mm)"));
    EXPECT_EQ(formatIrReading(RONNY_IR_FRONT, RONNY_IR_BELOW_RANGE), QStringLiteral("below range (< 148 mm)"));
    EXPECT_EQ(formatIrReading(RONNY_IR_FRONT, RONNY_IR_ABOVE_RANGE), QStringLiteral("above range (> 891 mm)"));
    for (int sensor = 0; sensor < RONNY_IR_COUNT; ++sensor) {
        EXPECT_FALSE(formatIrReading(sensor, 0).contains(QStringLiteral("0 mm")));
        EXPECT_FALSE(formatIrReading(sensor, 65535).contains(QStringLiteral("65535")));
    }
}
