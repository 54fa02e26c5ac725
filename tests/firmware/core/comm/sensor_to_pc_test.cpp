// The sensor core and the comm core together, joined by the bus layer's
// queues the way the chip's TWI driver joins them: what reaches the PC.
#include <gtest/gtest.h>

#include <vector>

#include "core/bus/bus_address.h"
#include "core/bus/bus_queue.h"
#include "core/comm/comm_unit.h"
#include "core/sensor/sensor_unit.h"

namespace {

using Bytes = std::vector<uint8_t>;

struct Link {
    bus_queue bus{};
    std::vector<Bytes> pc;

    static int bus_send(void *context, uint8_t address, const uint8_t *frame, uint8_t length)
    {
        return bus_queue_push(&static_cast<Link *>(context)->bus, address, frame, length);
    }
    static void set_reference_pwm(void *, uint8_t) {}
    static int uart_write(void *context, const uint8_t *bytes, uint8_t length)
    {
        static_cast<Link *>(context)->pc.emplace_back(bytes, bytes + length);
        return 1;
    }
};

class SensorToPcTest : public ::testing::Test {
protected:
    void SetUp() override
    {
        bus_queue_init(&link.bus);
        sensor_unit_outputs sensor_out{&link, &Link::bus_send, &Link::set_reference_pwm};
        sensor_unit_init(&sensor, &sensor_out, 0);
        comm_unit_outputs comm_out{&link, &Link::bus_send, &Link::uart_write, nullptr, nullptr};
        comm_unit_init(&comm, &comm_out, 0);
    }

    // Delivers the queued frames to the comm unit (general call and comm address).
    void deliver(uint32_t now_ms)
    {
        bus_frame frame;
        while (bus_queue_pop(&link.bus, &frame)) {
            if (frame.address == BUS_ADDRESS_GENERAL_CALL || frame.address == BUS_ADDRESS_COMM) {
                comm_unit_bus_frame(&comm, frame.data, frame.length, now_ms);
            }
        }
        comm_unit_tick(&comm, now_ms);
    }

    Link link;
    sensor_unit sensor{};
    comm_unit comm{};
};

TEST_F(SensorToPcTest, OneSecondOfSamplingGivesFiveRelaysWithTheSensorsData)
{
    std::vector<Bytes> readings;
    for (uint32_t now = 0; now < 1000; now++) {
        if (sensor_unit_samples_due(&sensor, now)) {
            sensor_samples samples{{300, 320, 340, 360, 20}, 0};
            sensor_unit_samples(&sensor, &samples, now);
            const bus_frame *sent = bus_queue_peek(&link.bus);
            ASSERT_NE(sent, nullptr);
            readings.emplace_back(sent->data, sent->data + sent->length);
        }
        deliver(now);
    }
    ASSERT_EQ(readings.size(), 25u);
    ASSERT_EQ(link.pc.size(), 5u);
    for (size_t i = 0; i < link.pc.size(); i++) {
        const Bytes &relay = link.pc[i];
        const Bytes &reading = readings[5 * i];
        EXPECT_EQ(relay[0], RONNY_HDR_SENSOR_RELAY);
        EXPECT_EQ(Bytes(relay.begin() + 1, relay.end()), Bytes(reading.begin() + 1, reading.end()));
    }
}

TEST_F(SensorToPcTest, DrivingOneMetreReachesThePcAsOneMetre)
{
    // 1000 mm / (2 * 90 / 256) mm per tick = 1422 ticks per wheel, at 1.5
    // ticks per ms per wheel (about 1 m/s). Forward on both connectors:
    // B low on WHEEL_ENC_L, high on WHEEL_ENC_R.
    long pc_distance = 0;
    long pc_rotation = 0;
    size_t odometry_relays = 0;
    uint32_t now = 0;
    for (int tick = 0; tick < 1422; tick++) {
        sensor_unit_encoder_edge(&sensor, SENSOR_ENCODER_L, 1, 0, now);
        sensor_unit_encoder_edge(&sensor, SENSOR_ENCODER_R, 1, 1, now);
        if (tick % 3 == 0) {
            now++;
        }
        deliver(now);
    }
    for (int i = 0; i < 20; i++) { // let the last sums out
        now += RELAY_ODOMETRY_PERIOD_MS;
        deliver(now);
    }
    for (const Bytes &frame : link.pc) {
        ronny_message message{};
        ASSERT_TRUE(ronny_unpack(RONNY_DIALECT_STANDARD, frame.data(), frame.size(), &message));
        if (message.id == RONNY_MSG_BUS_HEALTH) {
            continue; // once a second, the comm unit's own report
        }
        ASSERT_EQ(message.id, RONNY_MSG_ODOMETRY);
        pc_distance += message.u.odometry.distance_mm;
        pc_rotation += message.u.odometry.rotation_deg;
        ++odometry_relays;
    }
    // 999.84 mm driven. The sensor has sent 316 messages (999 whole mm) and
    // holds the rest of the last ticks; whole mm reach the PC.
    EXPECT_EQ(pc_distance, 999);
    EXPECT_EQ(pc_rotation, 0);
    EXPECT_LE(odometry_relays, static_cast<size_t>(now / RELAY_ODOMETRY_PERIOD_MS + 1));
}

} // namespace
