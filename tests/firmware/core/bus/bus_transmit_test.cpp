#include <gtest/gtest.h>

#include "core/bus/bus_transmit.h"

namespace {

class BusTransmitTest : public ::testing::Test {
protected:
    void SetUp() override { bus_transmit_init(&tx); }

    void enqueue(uint8_t header)
    {
        uint8_t frame[1] = {header};
        ASSERT_TRUE(bus_transmit_enqueue(&tx, 0x09, frame, 1));
    }

    uint8_t front_header() const
    {
        const bus_frame *frame = bus_transmit_next(&tx);
        return frame == nullptr ? 0 : frame->data[0];
    }

    bus_transmit tx{};
};

TEST_F(BusTransmitTest, SentFrameLeavesTheQueue)
{
    enqueue(0xC1);
    enqueue(0xC2);
    EXPECT_TRUE(bus_transmit_report(&tx, BUS_OUTCOME_SENT));
    EXPECT_EQ(front_header(), 0xC2);
    EXPECT_EQ(tx.counters.sent, 1u);
}

TEST_F(BusTransmitTest, LostArbitrationIsRetriedThenSucceeds)
{
    enqueue(0xC1);
    EXPECT_FALSE(bus_transmit_report(&tx, BUS_OUTCOME_ARBITRATION_LOST));
    EXPECT_EQ(front_header(), 0xC1);
    EXPECT_FALSE(bus_transmit_report(&tx, BUS_OUTCOME_NACK));
    EXPECT_TRUE(bus_transmit_report(&tx, BUS_OUTCOME_SENT));
    EXPECT_EQ(tx.counters.arbitration_lost, 1u);
    EXPECT_EQ(tx.counters.nacked, 1u);
    EXPECT_EQ(tx.counters.dropped, 0u);
    EXPECT_EQ(tx.counters.retries, 2u);
    EXPECT_EQ(bus_transmit_pending(&tx), 0);
}

TEST_F(BusTransmitTest, GivesUpAfterTheLastAttemptAndCountsADrop)
{
    enqueue(0xC1);
    enqueue(0xC2);
    for (unsigned attempt = 1; attempt < BUS_TRANSMIT_MAX_ATTEMPTS; attempt++) {
        EXPECT_FALSE(bus_transmit_report(&tx, BUS_OUTCOME_NACK)) << attempt;
        EXPECT_EQ(front_header(), 0xC1);
    }
    EXPECT_TRUE(bus_transmit_report(&tx, BUS_OUTCOME_NACK));
    EXPECT_EQ(tx.counters.dropped, 1u);
    EXPECT_EQ(tx.counters.nacked, BUS_TRANSMIT_MAX_ATTEMPTS);
    // Every failed try but the last was followed by another.
    EXPECT_EQ(tx.counters.retries, BUS_TRANSMIT_MAX_ATTEMPTS - 1u);
    // The next frame starts with a full set of attempts.
    EXPECT_EQ(front_header(), 0xC2);
    for (unsigned attempt = 1; attempt < BUS_TRANSMIT_MAX_ATTEMPTS; attempt++) {
        EXPECT_FALSE(bus_transmit_report(&tx, BUS_OUTCOME_ARBITRATION_LOST));
    }
    EXPECT_TRUE(bus_transmit_report(&tx, BUS_OUTCOME_SENT));
    EXPECT_EQ(tx.counters.sent, 1u);
    EXPECT_EQ(tx.counters.dropped, 1u);
}

TEST_F(BusTransmitTest, ReportOnEmptyQueueChangesNothing)
{
    EXPECT_FALSE(bus_transmit_report(&tx, BUS_OUTCOME_SENT));
    EXPECT_EQ(tx.counters.sent, 0u);
}

TEST_F(BusTransmitTest, FullQueueRejects)
{
    uint8_t frame[1] = {0xC1};
    for (unsigned i = 0; i < BUS_QUEUE_CAPACITY; i++) {
        ASSERT_TRUE(bus_transmit_enqueue(&tx, 0x09, frame, 1));
    }
    EXPECT_FALSE(bus_transmit_enqueue(&tx, 0x09, frame, 1));
    EXPECT_EQ(bus_transmit_rejected(&tx), 1);
}

} // namespace
