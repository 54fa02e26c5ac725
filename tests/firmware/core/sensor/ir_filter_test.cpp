#include <gtest/gtest.h>

#include "core/sensor/ir_filter.h"

namespace {

TEST(IrFilter, FirstSampleIsItsOwnMean)
{
    ir_filter filter;
    ir_filter_init(&filter);
    const uint16_t sample[RONNY_IR_COUNT] = {100, 200, 300, 400, 500};
    uint16_t mean[RONNY_IR_COUNT] = {};
    ir_filter_add(&filter, sample, mean);
    for (unsigned i = 0; i < RONNY_IR_COUNT; i++) {
        EXPECT_EQ(mean[i], sample[i]);
    }
}

TEST(IrFilter, MeanOfTheLastTwoOnly)
{
    ir_filter filter;
    ir_filter_init(&filter);
    const uint16_t first[RONNY_IR_COUNT] = {1000, 0, 10, 20, 30};
    const uint16_t second[RONNY_IR_COUNT] = {200, 100, 11, 20, 1023};
    const uint16_t third[RONNY_IR_COUNT] = {400, 300, 11, 0, 1023};
    uint16_t mean[RONNY_IR_COUNT] = {};
    ir_filter_add(&filter, first, mean);
    ir_filter_add(&filter, second, mean);
    EXPECT_EQ(mean[0], 600);
    EXPECT_EQ(mean[1], 50);
    EXPECT_EQ(mean[2], 11); // 10.5 rounds half up
    EXPECT_EQ(mean[3], 20);
    EXPECT_EQ(mean[4], 527); // 526.5
    ir_filter_add(&filter, third, mean);
    EXPECT_EQ(mean[0], 300); // first sample no longer counts
    EXPECT_EQ(mean[1], 200);
    EXPECT_EQ(mean[2], 11);
    EXPECT_EQ(mean[3], 10);
    EXPECT_EQ(mean[4], 1023);
}

} // namespace
