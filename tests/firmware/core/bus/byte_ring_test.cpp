#include <gtest/gtest.h>

#include "core/bus/byte_ring.h"

namespace {

class ByteRingTest : public ::testing::Test {
protected:
    void SetUp() override { ASSERT_TRUE(byte_ring_init(&ring, storage, sizeof storage)); }

    volatile uint8_t storage[8] = {};
    byte_ring ring{};
};

TEST_F(ByteRingTest, HoldsOneLessThanItsStorage)
{
    EXPECT_EQ(byte_ring_free(&ring), 7);
    for (uint8_t i = 0; i < 7; i++) {
        EXPECT_TRUE(byte_ring_put(&ring, i));
    }
    EXPECT_FALSE(byte_ring_put(&ring, 99));
    EXPECT_EQ(ring.overflows, 1);
    EXPECT_EQ(byte_ring_count(&ring), 7);
    EXPECT_EQ(byte_ring_free(&ring), 0);
}

TEST_F(ByteRingTest, KeepsOrderAcrossManyWraps)
{
    uint8_t next_in = 0;
    uint8_t next_out = 0;
    for (int round = 0; round < 200; round++) {
        for (int i = 0; i < 5; i++) {
            ASSERT_TRUE(byte_ring_put(&ring, next_in++));
        }
        for (int i = 0; i < 5; i++) {
            uint8_t byte = 0;
            ASSERT_TRUE(byte_ring_get(&ring, &byte));
            EXPECT_EQ(byte, next_out++);
        }
    }
    uint8_t byte = 0;
    EXPECT_FALSE(byte_ring_get(&ring, &byte));
    EXPECT_EQ(ring.overflows, 0);
}

TEST_F(ByteRingTest, PutAllIsAllOrNothing)
{
    const uint8_t frame[5] = {1, 2, 3, 4, 5};
    EXPECT_TRUE(byte_ring_put_all(&ring, frame, 5));
    EXPECT_FALSE(byte_ring_put_all(&ring, frame, 3)); // only 2 free
    EXPECT_EQ(byte_ring_count(&ring), 5);
    EXPECT_EQ(ring.overflows, 1);
    EXPECT_TRUE(byte_ring_put_all(&ring, frame, 2));
    uint8_t byte = 0;
    for (uint8_t expected : {1, 2, 3, 4, 5, 1, 2}) {
        ASSERT_TRUE(byte_ring_get(&ring, &byte));
        EXPECT_EQ(byte, expected);
    }
}

TEST(ByteRing, UnusableStorageRefusesEverything)
{
    byte_ring ring{};
    volatile uint8_t one[1] = {};
    EXPECT_FALSE(byte_ring_init(&ring, one, 1));
    EXPECT_FALSE(byte_ring_put(&ring, 1));
    uint8_t byte = 0;
    EXPECT_FALSE(byte_ring_get(&ring, &byte));
    EXPECT_EQ(byte_ring_free(&ring), 0);
    EXPECT_FALSE(byte_ring_init(&ring, nullptr, 10));
}

} // namespace
