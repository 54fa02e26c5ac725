// The sensor history keeps what the user asks it to keep.
#include <gtest/gtest.h>

#include "model/sensor_history.hpp"
#include "sensor_samples.hpp"

using namespace ronny::model;
using namespace ronny::test;

TEST(SensorHistory, KeepsTheBufferLengthTheUserSets)
{
    SensorHistory history;
    history.setBufferSeconds(10);
    fillSeconds(history, 0, 100);
    // Old data goes in bulk, a tenth of the buffer at a time.
    EXPECT_GE(history.firstTime(), history.lastTime() - 10 * 1.1 - 0.2);
    history.setBufferSeconds(SensorHistory::kWholeSession);
    fillSeconds(history, 100.2, 200);
    EXPECT_LT(history.firstTime(), 100);
}
