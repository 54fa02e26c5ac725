#include <gtest/gtest.h>

#include "sim/i2c_bus.hpp"

extern "C" {
#include "core/bus/bus_address.h"
#include "protocol/ronny_protocol.h"
}

using namespace ronny::sim;

namespace {

// Runs the bus until nothing is left to do; returns the time it got quiet.
SimTime runIdle(I2cBus &bus, SimTime now = 0)
{
    for (int guard = 0; guard < 1000; ++guard) {
        const SimTime next = bus.nextEvent(now);
        if (next == kNever)
            return now;
        now = next;
        bus.advance(now);
    }
    ADD_FAILURE() << "bus never got idle";
    return now;
}

void enqueue(I2cBus &bus, Unit unit, const uint8_t *frame, uint8_t length)
{
    ASSERT_EQ(bus_transmit_enqueue(&bus.transmitter(unit), bus_address_for_header(frame[0]), frame, length), 1);
}

} // namespace

// The 2015 bus clock: 357 kHz, 2.8 us a bit.
TEST(I2cBus, ATransactionTakesItsWireTimeAt357kbps)
{
    I2cBus bus;
    uint8_t frame[RONNY_MAX_FRAME];
    const uint8_t length = static_cast<uint8_t>(ronny_pack_position(frame, sizeof frame, 16, 16));
    enqueue(bus, Unit::Control, frame, length);
    EXPECT_EQ(bus.nextEvent(0), 0);
    bus.advance(0);
    EXPECT_TRUE(bus.busy());
    // START + (address + 3 bytes) x 9 bits + STOP + bus free: 39 bits of 2.8 us.
    EXPECT_EQ(bus.nextEvent(0), 39 * 2800);
    EXPECT_EQ(i2cTransactionTime(RONNY_LEN_SENSOR_READINGS), (3 + 9 * 12) * 2800);
    bus.advance(39 * 2800);
    bus_frame received;
    ASSERT_EQ(bus_queue_pop(&bus.receiver(Unit::Comm), &received), 1);
    EXPECT_EQ(received.data[0], RONNY_HDR_POSITION);
    EXPECT_EQ(bus_queue_count(&bus.receiver(Unit::Control)), 0);
    EXPECT_EQ(bus_queue_count(&bus.receiver(Unit::Sensor)), 0);
}

TEST(I2cBus, AGeneralCallReachesBothOtherUnits)
{
    I2cBus bus;
    uint8_t frame[RONNY_MAX_FRAME];
    const uint8_t length = static_cast<uint8_t>(ronny_pack_tape_found(frame, sizeof frame));
    enqueue(bus, Unit::Sensor, frame, length);
    runIdle(bus);
    EXPECT_EQ(bus_queue_count(&bus.receiver(Unit::Control)), 1);
    EXPECT_EQ(bus_queue_count(&bus.receiver(Unit::Comm)), 1);
    EXPECT_EQ(bus_queue_count(&bus.receiver(Unit::Sensor)), 0);
}

TEST(I2cBus, UnitsStartingTogetherArbitrateAndTheLoserFollows)
{
    I2cBus bus;
    uint8_t toPc[RONNY_MAX_FRAME], broadcast[RONNY_MAX_FRAME];
    const auto toPcLength = static_cast<uint8_t>(ronny_pack_mapped_wall(toPc, sizeof toPc, 3, 4));
    const auto broadcastLength = static_cast<uint8_t>(ronny_pack_tape_found(broadcast, sizeof broadcast));
    enqueue(bus, Unit::Control, toPc, toPcLength);
    enqueue(bus, Unit::Sensor, broadcast, broadcastLength);
    bus.advance(0);
    // The general call (address 0) wins: its first byte has more zero bits.
    EXPECT_EQ(bus.counters().arbitrations, 1u);
    EXPECT_EQ(bus.transmitter(Unit::Control).counters.arbitration_lost, 1u);
    const SimTime end = runIdle(bus);
    EXPECT_EQ(end, i2cTransactionTime(broadcastLength) + i2cTransactionTime(toPcLength));
    EXPECT_EQ(bus.counters().transactions, 2u);
    // The comm unit got both, the broadcast first.
    bus_frame first, second;
    ASSERT_EQ(bus_queue_pop(&bus.receiver(Unit::Comm), &first), 1);
    ASSERT_EQ(bus_queue_pop(&bus.receiver(Unit::Comm), &second), 1);
    EXPECT_EQ(first.data[0], RONNY_HDR_TAPE_FOUND);
    EXPECT_EQ(second.data[0], RONNY_HDR_MAPPED_WALL);
}

TEST(I2cBus, AFullReceiverRefusesAndTheSenderDropsAfterItsRetries)
{
    I2cBus bus;
    uint8_t frame[RONNY_MAX_FRAME];
    const auto length = static_cast<uint8_t>(ronny_pack_drive_forward(frame, sizeof frame));
    for (unsigned i = 0; i < BUS_QUEUE_CAPACITY; ++i)
        ASSERT_EQ(bus_queue_push(&bus.receiver(Unit::Control), BUS_ADDRESS_CONTROL, frame, length), 1);
    enqueue(bus, Unit::Comm, frame, length);
    const SimTime end = runIdle(bus);
    EXPECT_EQ(bus.counters().nacks, BUS_TRANSMIT_MAX_ATTEMPTS);
    EXPECT_EQ(bus.transmitter(Unit::Comm).counters.dropped, 1u);
    // A refused address costs only the address byte.
    EXPECT_EQ(end, BUS_TRANSMIT_MAX_ATTEMPTS * i2cTransactionTime(0));
}

TEST(I2cBus, OneTransactionAtATimeKeepsEachUnitsOrder)
{
    I2cBus bus;
    uint8_t frame[RONNY_MAX_FRAME];
    for (uint8_t i = 0; i < 5; ++i) {
        const auto length = static_cast<uint8_t>(ronny_pack_mapped_square(frame, sizeof frame, i, 1));
        enqueue(bus, Unit::Control, frame, length);
    }
    const SimTime end = runIdle(bus);
    EXPECT_EQ(end, 5 * i2cTransactionTime(RONNY_LEN_MAPPED_SQUARE));
    for (uint8_t i = 0; i < 5; ++i) {
        bus_frame received;
        ASSERT_EQ(bus_queue_pop(&bus.receiver(Unit::Comm), &received), 1);
        EXPECT_EQ(received.data[1], i);
    }
}
