#include <gtest/gtest.h>

#include <vector>

#include "core/bus/bus_address.h"
#include "core/comm/comm_unit.h"

namespace {

using Bytes = std::vector<uint8_t>;

struct BusFrame {
    uint8_t address;
    Bytes bytes;
};

struct FakeHardware {
    std::vector<BusFrame> bus;
    std::vector<Bytes> uart;
    std::vector<uint16_t> tones;
    comm_link_counters link{};
    bool uart_full = false;

    static void set_tone(void *context, uint16_t hz)
    {
        static_cast<FakeHardware *>(context)->tones.push_back(hz);
    }

    static void read_link_counters(void *context, comm_link_counters *counters)
    {
        *counters = static_cast<FakeHardware *>(context)->link;
    }

    static int bus_send(void *context, uint8_t address, const uint8_t *frame, uint8_t length)
    {
        static_cast<FakeHardware *>(context)->bus.push_back({address, Bytes(frame, frame + length)});
        return 1;
    }

    static int uart_write(void *context, const uint8_t *bytes, uint8_t length)
    {
        auto *self = static_cast<FakeHardware *>(context);
        if (self->uart_full) {
            return 0;
        }
        self->uart.emplace_back(bytes, bytes + length);
        return 1;
    }
};

class CommUnitTest : public ::testing::Test {
protected:
    void SetUp() override
    {
        comm_unit_outputs outputs{&hw, &FakeHardware::bus_send, &FakeHardware::uart_write,
                                  &FakeHardware::set_tone, &FakeHardware::read_link_counters};
        comm_unit_init(&unit, &outputs, 0);
    }

    void from_pc(const Bytes &bytes, uint32_t now_ms = 0)
    {
        for (uint8_t byte : bytes) {
            comm_unit_uart_byte(&unit, byte, now_ms);
        }
    }

    void from_bus(const Bytes &frame, uint32_t now_ms = 0)
    {
        comm_unit_bus_frame(&unit, frame.data(), static_cast<uint8_t>(frame.size()), now_ms);
    }

    static Bytes odometry_frame(int8_t distance, int8_t rotation)
    {
        Bytes frame(RONNY_LEN_ODOMETRY);
        EXPECT_EQ(ronny_pack_odometry(frame.data(), frame.size(), distance, rotation),
                  frame.size());
        return frame;
    }

    static Bytes sensor_frame(uint16_t base)
    {
        const uint16_t mm[RONNY_IR_COUNT] = {base, uint16_t(base + 1), uint16_t(base + 2),
                                             uint16_t(base + 3), 65535};
        Bytes frame(RONNY_LEN_SENSOR_READINGS);
        EXPECT_EQ(ronny_pack_sensor_readings(frame.data(), frame.size(), mm), frame.size());
        return frame;
    }

    // What reached the PC with one header (the bus health report comes once
    // a second besides).
    size_t to_pc_with(uint8_t header) const
    {
        size_t count = 0;
        for (const Bytes &frame : hw.uart)
            count += frame[0] == header;
        return count;
    }

    FakeHardware hw;
    comm_unit unit{};
};

TEST_F(CommUnitTest, DriveCommandsAndGainsGoToTheControlUnit)
{
    from_pc({RONNY_HDR_DRIVE_FORWARD, RONNY_HDR_SET_KP, 100, RONNY_HDR_SET_MOTOR_TRIM, 0xFB});
    ASSERT_EQ(hw.bus.size(), 3u);
    for (const BusFrame &frame : hw.bus) {
        EXPECT_EQ(frame.address, BUS_ADDRESS_CONTROL);
    }
    EXPECT_EQ(hw.bus[0].bytes, Bytes{RONNY_HDR_DRIVE_FORWARD});
    EXPECT_EQ(hw.bus[1].bytes, (Bytes{RONNY_HDR_SET_KP, 100}));
    EXPECT_EQ(hw.bus[2].bytes, (Bytes{RONNY_HDR_SET_MOTOR_TRIM, 0xFB}));
    EXPECT_TRUE(hw.uart.empty());
}

TEST_F(CommUnitTest, CalibrationGoesToTheSensorUnit)
{
    from_pc({RONNY_HDR_CALIBRATE_TAPE_SENSOR});
    ASSERT_EQ(hw.bus.size(), 1u);
    EXPECT_EQ(hw.bus[0].address, BUS_ADDRESS_SENSOR);
    EXPECT_EQ(hw.bus[0].bytes, Bytes{RONNY_HDR_CALIBRATE_TAPE_SENSOR});
}

TEST_F(CommUnitTest, UnknownPcBytesAreDroppedAndCounted)
{
    from_pc({'x', 'y', RONNY_HDR_SENSOR_RELAY, 0x00, RONNY_HDR_TURN_RIGHT, 0xFF});
    ASSERT_EQ(hw.bus.size(), 1u);
    EXPECT_EQ(hw.bus[0].bytes, Bytes{RONNY_HDR_TURN_RIGHT});
    EXPECT_EQ(comm_unit_pc_bytes_dropped(&unit), 5u);
}

// w d a s e q from a terminal drive the robot, as in 2015.
TEST_F(CommUnitTest, TerminalKeysGoToTheControlUnitAsDriveCommands)
{
    from_pc({'w', 'q'});
    ASSERT_EQ(hw.bus.size(), 2u);
    EXPECT_EQ(hw.bus[0].address, BUS_ADDRESS_CONTROL);
    EXPECT_EQ(hw.bus[0].bytes, Bytes{RONNY_HDR_DRIVE_FORWARD});
    EXPECT_EQ(hw.bus[1].bytes, Bytes{RONNY_HDR_DRIVE_FORWARD_LEFT});
}

TEST_F(CommUnitTest, TheRegulatorRequestGoesToTheControlUnitAndItsReportToThePc)
{
    from_pc({RONNY_HDR_REQUEST_REGULATOR_SETTINGS});
    ASSERT_EQ(hw.bus.size(), 1u);
    EXPECT_EQ(hw.bus[0].address, BUS_ADDRESS_CONTROL);
    const Bytes report = {RONNY_HDR_REGULATOR_SETTINGS, 100, 145, 4};
    from_bus(report);
    ASSERT_EQ(hw.uart.size(), 1u);
    EXPECT_EQ(hw.uart[0], report);
}

TEST_F(CommUnitTest, ThePhaseRequestGoesToTheControlUnitAndThePhaseToThePc)
{
    from_pc({0xCC});
    ASSERT_EQ(hw.bus.size(), 1u);
    EXPECT_EQ(hw.bus[0].address, BUS_ADDRESS_CONTROL);
    EXPECT_EQ(hw.bus[0].bytes, Bytes{0xCC});
    const Bytes phase = {0x37, 4, 16, 16}; // grab_package at the start square
    from_bus(phase);
    ASSERT_EQ(hw.uart.size(), 1u);
    EXPECT_EQ(hw.uart[0], phase);
}

// play_sound from the control unit sounds the buzzer and goes nowhere else.
TEST_F(CommUnitTest, TheSirenPlaysUntilStopped)
{
    from_bus({RONNY_HDR_PLAY_SOUND, RONNY_SOUND_TUNE_SIREN});
    EXPECT_TRUE(hw.uart.empty());
    ASSERT_EQ(hw.tones.size(), 1u);
    EXPECT_EQ(hw.tones[0], 932); // Bb, a quarter note
    comm_unit_note_ticks(&unit, SOUND_QUARTER_TICKS);
    EXPECT_EQ(hw.tones.back(), 698); // F
    comm_unit_note_ticks(&unit, SOUND_QUARTER_TICKS);
    EXPECT_EQ(hw.tones.back(), 932); // and round again
    from_bus({RONNY_HDR_PLAY_SOUND, RONNY_SOUND_STOP});
    EXPECT_EQ(hw.tones.back(), 0);
    EXPECT_EQ(unit.counters.sounds, 2u);
}

TEST_F(CommUnitTest, TheFanfarePlaysOnceAndAnEmptySlotIsIgnored)
{
    from_bus({RONNY_HDR_PLAY_SOUND, 7}); // no tune there
    EXPECT_TRUE(hw.tones.empty());
    EXPECT_EQ(unit.counters.bus_ignored, 1u);
    from_bus({RONNY_HDR_PLAY_SOUND, RONNY_SOUND_TUNE_FANFARE});
    EXPECT_EQ(hw.tones.back(), 392);
    for (int i = 0; i < 10000; ++i)
        comm_unit_note_ticks(&unit, 1);
    EXPECT_EQ(hw.tones.back(), 0); // over, silent
    EXPECT_GE(hw.tones.size(), 6u);
}

// Once a second: lost arbitration, retries, dropped frames (the bus's, the
// UART's refusals and bus frames the unit did not know) and UART overruns.
TEST_F(CommUnitTest, BusHealthGoesToThePcOnceASecond)
{
    hw.link = {3, 258, 2, 65537};
    from_bus({0x00}); // not a message: ignored, counted as dropped
    comm_unit_tick(&unit, 999);
    EXPECT_TRUE(hw.uart.empty());
    comm_unit_tick(&unit, 1000);
    ASSERT_EQ(hw.uart.size(), 1u);
    EXPECT_EQ(hw.uart[0], (Bytes{RONNY_HDR_BUS_HEALTH, 0, 3, 1, 2, 0, 3, 0, 1}));
    comm_unit_tick(&unit, 1500);
    EXPECT_EQ(hw.uart.size(), 1u);
    comm_unit_tick(&unit, 2000);
    EXPECT_EQ(hw.uart.size(), 2u);
}

TEST_F(CommUnitTest, StalledPcFrameIsAbandonedByTheTick)
{
    from_pc({RONNY_HDR_SET_KD}, 0);
    comm_unit_tick(&unit, PC_FRAME_TIMEOUT_MS + 1);
    from_pc({RONNY_HDR_DRIVE_BACKWARD}, PC_FRAME_TIMEOUT_MS + 2);
    ASSERT_EQ(hw.bus.size(), 1u);
    EXPECT_EQ(hw.bus[0].bytes, Bytes{RONNY_HDR_DRIVE_BACKWARD});
    EXPECT_EQ(comm_unit_pc_bytes_dropped(&unit), 1u);
}

TEST_F(CommUnitTest, ControlMessagesReachThePcAsTheyAre)
{
    Bytes position(RONNY_LEN_POSITION);
    ronny_pack_position(position.data(), position.size(), 16, 17);
    Bytes manual(RONNY_LEN_MANUAL_MODE);
    ronny_pack_manual_mode(manual.data(), manual.size());
    from_bus(position);
    from_bus(manual);
    ASSERT_EQ(hw.uart.size(), 2u);
    EXPECT_EQ(hw.uart[0], position);
    EXPECT_EQ(hw.uart[1], manual);
}

TEST_F(CommUnitTest, TapeFoundAndTapeReferenceAreRelayed)
{
    Bytes tape(RONNY_LEN_TAPE_FOUND);
    ronny_pack_tape_found(tape.data(), tape.size());
    Bytes reference(RONNY_LEN_TAPE_REFERENCE);
    ronny_pack_tape_reference(reference.data(), reference.size(), 152);
    from_bus(tape);
    from_bus(reference);
    ASSERT_EQ(hw.uart.size(), 2u);
    EXPECT_EQ(hw.uart[0], tape);
    EXPECT_EQ(hw.uart[1], (Bytes{RONNY_HDR_TAPE_REFERENCE, 152}));
}

TEST_F(CommUnitTest, EveryFifthSensorReadingGoesToThePcAsB0WithTheSameData)
{
    for (uint16_t i = 0; i < 10; i++) {
        from_bus(sensor_frame(static_cast<uint16_t>(100 + 10 * i)), 40u * i);
    }
    ASSERT_EQ(hw.uart.size(), 2u);
    const Bytes first = sensor_frame(100);
    const Bytes sixth = sensor_frame(150);
    EXPECT_EQ(hw.uart[0][0], RONNY_HDR_SENSOR_RELAY);
    EXPECT_EQ(hw.uart[0].size(), static_cast<size_t>(RONNY_LEN_SENSOR_RELAY));
    EXPECT_EQ(Bytes(hw.uart[0].begin() + 1, hw.uart[0].end()), Bytes(first.begin() + 1, first.end()));
    EXPECT_EQ(Bytes(hw.uart[1].begin() + 1, hw.uart[1].end()), Bytes(sixth.begin() + 1, sixth.end()));
}

TEST_F(CommUnitTest, OdometryIsSummedToAtMostOneRelayAPeriod)
{
    // 1 kHz of 0x41 for one second: 3 mm and 1 degree each.
    size_t relays_in_the_second = 0;
    for (uint32_t now = 0; now < 1000; now++) {
        size_t before = to_pc_with(RONNY_HDR_ODOMETRY);
        from_bus(odometry_frame(3, 1), now);
        comm_unit_tick(&unit, now);
        relays_in_the_second += to_pc_with(RONNY_HDR_ODOMETRY) - before;
    }
    EXPECT_EQ(relays_in_the_second, 1000u / RELAY_ODOMETRY_PERIOD_MS); // at 0, 2, 4, ... ms
    // Afterwards the rest still summed drains.
    for (uint32_t now = 1000; now < 10000; now += RELAY_ODOMETRY_PERIOD_MS) {
        comm_unit_tick(&unit, now);
    }
    long sent_distance = 0;
    long sent_rotation = 0;
    for (const Bytes &frame : hw.uart) {
        ronny_message message{};
        ASSERT_TRUE(ronny_unpack(RONNY_DIALECT_STANDARD, frame.data(), frame.size(), &message));
        if (message.id == RONNY_MSG_BUS_HEALTH)
            continue;
        ASSERT_EQ(message.id, RONNY_MSG_ODOMETRY);
        sent_distance += message.u.odometry.distance_mm;
        sent_rotation += message.u.odometry.rotation_deg;
    }
    EXPECT_EQ(sent_distance, 3000);
    EXPECT_EQ(sent_rotation, 1000);
}

TEST_F(CommUnitTest, OdometryRelaysAreAtLeastAPeriodApart)
{
    // Every 0x41 goes at once when they come further apart than the period;
    // closer ones are summed into one relay a period.
    std::vector<uint32_t> relay_times;
    size_t sent = 0;
    for (uint32_t now = 0; now < 2000; now += RELAY_ODOMETRY_PERIOD_MS + 2, ++sent) {
        size_t before = to_pc_with(RONNY_HDR_ODOMETRY);
        from_bus(odometry_frame(1, -1), now);
        comm_unit_tick(&unit, now);
        if (to_pc_with(RONNY_HDR_ODOMETRY) != before) {
            relay_times.push_back(now);
        }
    }
    EXPECT_EQ(relay_times.size(), sent);
    relay_times.clear();
    for (uint32_t now = 2000; now < 4000; now += 1) {
        size_t before = to_pc_with(RONNY_HDR_ODOMETRY);
        from_bus(odometry_frame(1, -1), now);
        comm_unit_tick(&unit, now);
        if (to_pc_with(RONNY_HDR_ODOMETRY) != before) {
            relay_times.push_back(now);
        }
    }
    ASSERT_GE(relay_times.size(), 2000u / RELAY_ODOMETRY_PERIOD_MS - 1);
    EXPECT_LE(relay_times.size(), 2000u / RELAY_ODOMETRY_PERIOD_MS + 1);
    for (size_t i = 1; i < relay_times.size(); i++) {
        EXPECT_GE(relay_times[i] - relay_times[i - 1], RELAY_ODOMETRY_PERIOD_MS);
    }
}

TEST_F(CommUnitTest, OdometryRelaySaturatesAndCarries)
{
    from_bus(odometry_frame(1, 0), 0); // relayed at once
    for (int i = 0; i < 50; i++) {
        from_bus(odometry_frame(4, -3), 1); // 200 mm, -150 degrees within the period
    }
    comm_unit_tick(&unit, 200);
    comm_unit_tick(&unit, 400);
    ASSERT_EQ(hw.uart.size(), 3u);
    EXPECT_EQ(hw.uart[1], (Bytes{RONNY_HDR_ODOMETRY, 127, static_cast<uint8_t>(-128)}));
    EXPECT_EQ(hw.uart[2], (Bytes{RONNY_HDR_ODOMETRY, 73, static_cast<uint8_t>(-22)}));
}

TEST_F(CommUnitTest, FullUartLosesNoOdometry)
{
    hw.uart_full = true;
    from_bus(odometry_frame(5, 2), 0);
    EXPECT_EQ(unit.counters.uart_overflows, 1u);
    hw.uart_full = false;
    from_bus(odometry_frame(5, 2), 100);
    comm_unit_tick(&unit, 200);
    ASSERT_EQ(hw.uart.size(), 1u);
    EXPECT_EQ(hw.uart[0], (Bytes{RONNY_HDR_ODOMETRY, 10, 4}));
}

TEST_F(CommUnitTest, BusFramesNotForThePcAreIgnored)
{
    from_bus({RONNY_HDR_DRIVE_FORWARD});           // a PC command seen on the bus
    from_bus({RONNY_HDR_POSITION, 1});             // too short
    from_bus({0x00, 1, 2});                        // unknown header
    comm_unit_bus_frame(&unit, nullptr, 0, 0);
    EXPECT_TRUE(hw.uart.empty());
    EXPECT_EQ(unit.counters.bus_ignored, 4u);
}

} // namespace
