#include <gtest/gtest.h>

#include <vector>

#include "core/bus/bus_queue.h"

namespace {

// A frame whose bytes tell which one it is: header, then n, n+1, ...
std::vector<uint8_t> numbered_frame(uint8_t n, uint8_t length)
{
    std::vector<uint8_t> frame(length);
    for (uint8_t i = 0; i < length; i++) {
        frame[i] = static_cast<uint8_t>(n + i);
    }
    return frame;
}

class BusQueueTest : public ::testing::Test {
protected:
    void SetUp() override { bus_queue_init(&queue); }

    int push(uint8_t n, uint8_t length = 3, uint8_t address = 0x09)
    {
        std::vector<uint8_t> frame = numbered_frame(n, length);
        return bus_queue_push(&queue, address, frame.data(), length);
    }

    void expect_pop(uint8_t n, uint8_t length = 3, uint8_t address = 0x09)
    {
        bus_frame out{};
        ASSERT_TRUE(bus_queue_pop(&queue, &out));
        EXPECT_EQ(out.address, address);
        ASSERT_EQ(out.length, length);
        std::vector<uint8_t> expected = numbered_frame(n, length);
        EXPECT_EQ(std::vector<uint8_t>(out.data, out.data + out.length), expected);
    }

    bus_queue queue{};
};

TEST_F(BusQueueTest, StartsEmpty)
{
    EXPECT_EQ(bus_queue_count(&queue), 0);
    EXPECT_EQ(bus_queue_peek(&queue), nullptr);
    EXPECT_FALSE(bus_queue_pop(&queue, nullptr));
    EXPECT_EQ(bus_queue_rejected(&queue), 0);
}

TEST_F(BusQueueTest, BurstComesOutInOrder)
{
    for (uint8_t n = 0; n < BUS_QUEUE_CAPACITY; n++) {
        ASSERT_TRUE(push(static_cast<uint8_t>(10 * n), static_cast<uint8_t>(1 + n % BUS_FRAME_MAX),
                         static_cast<uint8_t>(n)));
    }
    EXPECT_TRUE(bus_queue_is_full(&queue));
    for (uint8_t n = 0; n < BUS_QUEUE_CAPACITY; n++) {
        expect_pop(static_cast<uint8_t>(10 * n), static_cast<uint8_t>(1 + n % BUS_FRAME_MAX),
                   static_cast<uint8_t>(n));
    }
    EXPECT_EQ(bus_queue_count(&queue), 0);
}

TEST_F(BusQueueTest, FullQueueRefusesAndCountsWithoutLosingQueuedFrames)
{
    for (uint8_t n = 0; n < BUS_QUEUE_CAPACITY; n++) {
        ASSERT_TRUE(push(n));
    }
    EXPECT_FALSE(push(99));
    EXPECT_FALSE(push(98));
    EXPECT_EQ(bus_queue_rejected(&queue), 2);
    EXPECT_EQ(bus_queue_count(&queue), BUS_QUEUE_CAPACITY);
    for (uint8_t n = 0; n < BUS_QUEUE_CAPACITY; n++) {
        expect_pop(n);
    }
}

TEST_F(BusQueueTest, WrapsAroundManyTimesKeepingOrder)
{
    uint8_t next_in = 0;
    uint8_t next_out = 0;
    // Keep the queue between 3 and 5 deep so head and tail cross the end of
    // the slot array again and again.
    for (int round = 0; round < 100; round++) {
        while (bus_queue_count(&queue) < 5) {
            ASSERT_TRUE(push(next_in++, 11));
        }
        while (bus_queue_count(&queue) > 3) {
            expect_pop(next_out++, 11);
        }
    }
    while (bus_queue_count(&queue) > 0) {
        expect_pop(next_out++, 11);
    }
    EXPECT_EQ(next_in, next_out);
    EXPECT_EQ(bus_queue_rejected(&queue), 0);
}

TEST_F(BusQueueTest, PeekShowsTheOldestWithoutRemovingIt)
{
    push(1);
    push(2);
    const bus_frame *front = bus_queue_peek(&queue);
    ASSERT_NE(front, nullptr);
    EXPECT_EQ(front->data[0], 1);
    EXPECT_EQ(bus_queue_count(&queue), 2);
}

TEST_F(BusQueueTest, BadLengthsAreRejectedAndCounted)
{
    uint8_t frame[BUS_FRAME_MAX + 1] = {};
    EXPECT_FALSE(bus_queue_push(&queue, 0x09, frame, 0));
    EXPECT_FALSE(bus_queue_push(&queue, 0x09, frame, BUS_FRAME_MAX + 1));
    EXPECT_FALSE(bus_queue_push(&queue, 0x09, nullptr, 3));
    EXPECT_EQ(bus_queue_rejected(&queue), 3);
    EXPECT_EQ(bus_queue_count(&queue), 0);
    EXPECT_TRUE(bus_queue_push(&queue, 0x09, frame, BUS_FRAME_MAX));
}

TEST_F(BusQueueTest, PushCopiesTheBytes)
{
    uint8_t frame[3] = {0x30, 4, 5};
    ASSERT_TRUE(bus_queue_push(&queue, 0x0B, frame, 3));
    frame[1] = 77;
    const bus_frame *front = bus_queue_peek(&queue);
    ASSERT_NE(front, nullptr);
    EXPECT_EQ(front->data[1], 4);
}

} // namespace
