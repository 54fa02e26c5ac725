// libFuzzer target for the comm unit's relay between the bus and the PC.
// The input is a list of steps: a bus frame of any bytes, a well-formed
// 0x41 odometry or 0x40 sensor message with the input's values, a byte from
// the PC, or a pause; a UART that sometimes has no room. Properties:
//  - everything written to the PC, and everything sent on the bus, is one
//    valid frame (to the bus: a PC message to its receiver's address);
//  - odometry is conserved: what the bus brought is what the PC took plus
//    what the unit still holds (a refused relay is given back), and no two
//    tries to relay it are closer than RELAY_ODOMETRY_PERIOD_MS;
//  - the first and every fifth 0x40 is relayed at once as 0xB0 with the same
//    distances;
//  - the bus health (0xB1) goes at most once per period.
#include <cstdint>
#include <cstdlib>
#include <cstring>

extern "C" {
#include "core/bus/bus_address.h"
#include "core/comm/comm_unit.h"
#include "protocol/ronny_protocol.h"
}

namespace {

void check(bool condition)
{
    if (!condition)
        std::abort();
}

struct Harness {
    uint32_t now = 0;
    bool uartFull = false;
    int64_t odometryToPc[2] = {0, 0}; // distance, rotation taken by the UART
    bool odometryTried = false;
    uint32_t lastOdometryTry = 0;
    unsigned sensorRelays = 0;
    unsigned healthReports = 0;
    const uint16_t *expectedDistances = nullptr; // of the 0x40 being delivered
    const uint8_t *delivered = nullptr;           // the bus frame being delivered
    uint8_t deliveredLength = 0;
};

int uartWrite(void *context, const uint8_t *bytes, uint8_t length)
{
    auto *h = static_cast<Harness *>(context);
    ronny_message message;
    check(length >= 1 && ronny_unpack(RONNY_DIALECT_STANDARD, bytes, length, &message));
    // While a bus frame is delivered, what is not an odometry or sensor relay
    // is that frame passed on.
    const bool passedOn =
        h->delivered != nullptr && h->expectedDistances == nullptr && message.id != RONNY_MSG_ODOMETRY;
    if (passedOn) {
        // A message for the PC, as it came from the bus.
        check(length == h->deliveredLength && std::memcmp(bytes, h->delivered, length) == 0);
    } else if (message.id == RONNY_MSG_ODOMETRY) {
        const uint32_t since = h->now - h->lastOdometryTry;
        check(!h->odometryTried || since >= RELAY_ODOMETRY_PERIOD_MS);
        h->odometryTried = true;
        h->lastOdometryTry = h->now;
    } else if (message.id == RONNY_MSG_SENSOR_RELAY) {
        check(h->expectedDistances != nullptr);
        check(std::memcmp(message.u.distances_mm, h->expectedDistances, sizeof message.u.distances_mm) == 0);
        ++h->sensorRelays;
    } else if (message.id == RONNY_MSG_BUS_HEALTH) {
        ++h->healthReports;
    }
    if (h->uartFull)
        return 0;
    if (message.id == RONNY_MSG_ODOMETRY) {
        h->odometryToPc[0] += message.u.odometry.distance_mm;
        h->odometryToPc[1] += message.u.odometry.rotation_deg;
    }
    return 1;
}

int busSend(void *, uint8_t address, const uint8_t *frame, uint8_t length)
{
    ronny_message message;
    ronny_module sender;
    ronny_module receiver;
    check(length >= 1 && length <= BUS_FRAME_MAX);
    check(ronny_unpack(RONNY_DIALECT_STANDARD, frame, length, &message));
    check(ronny_route(static_cast<ronny_msg_id>(message.id), &sender, &receiver) && sender == RONNY_MODULE_PC);
    check(address == bus_address_for_header(frame[0]));
    return 1;
}

struct Input {
    const uint8_t *data;
    std::size_t size, at = 0;
    bool more() const { return at < size; }
    uint8_t next() { return at < size ? data[at++] : 0; }
};

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t *data, std::size_t size)
{
    Harness h;
    comm_unit_outputs outputs{};
    outputs.context = &h;
    outputs.bus_send = busSend;
    outputs.uart_write = uartWrite;
    comm_unit unit;
    comm_unit_init(&unit, &outputs, h.now);
    int64_t odometryFromBus[2] = {0, 0};
    unsigned sensorReadings = 0;
    Input in{data, size};
    while (in.more()) {
        const uint8_t op = in.next();
        h.uartFull = (op & 0x80) != 0;
        uint8_t frame[16];
        uint8_t length = 0;
        switch (op & 7) {
        case 0: // any bytes from the bus
            length = static_cast<uint8_t>(((op >> 3) & 0x0F) % (BUS_FRAME_MAX + 2));
            for (uint8_t i = 0; i < length; ++i)
                frame[i] = in.next();
            break;
        case 1: {
            const int8_t distance = static_cast<int8_t>(in.next());
            const int8_t rotation = static_cast<int8_t>(in.next());
            length = static_cast<uint8_t>(ronny_pack_odometry(frame, sizeof frame, distance, rotation));
            break;
        }
        case 2: {
            uint16_t mm[RONNY_IR_COUNT];
            for (uint16_t &value : mm)
                value = static_cast<uint16_t>(in.next() << 8 | in.next());
            length = static_cast<uint8_t>(ronny_pack_sensor_readings(frame, sizeof frame, mm));
            break;
        }
        case 3:
            comm_unit_uart_byte(&unit, in.next(), h.now);
            break;
        default: // a pause of 1 ms .. 16 s, then the main loop's tick
            h.now += 1u + (op >> 3) * static_cast<uint32_t>(1u + in.next() * 4u);
            comm_unit_tick(&unit, h.now);
        }
        if (length == 0)
            continue;
        ronny_message message;
        const bool valid = ronny_unpack(RONNY_DIALECT_STANDARD, frame, length, &message);
        const unsigned relaysBefore = h.sensorRelays;
        if (valid && message.id == RONNY_MSG_ODOMETRY) {
            odometryFromBus[0] += message.u.odometry.distance_mm;
            odometryFromBus[1] += message.u.odometry.rotation_deg;
        }
        h.expectedDistances = valid && message.id == RONNY_MSG_SENSOR_READINGS ? message.u.distances_mm : nullptr;
        h.delivered = frame;
        h.deliveredLength = length;
        comm_unit_bus_frame(&unit, frame, length, h.now);
        h.expectedDistances = nullptr;
        h.delivered = nullptr;
        if (valid && message.id == RONNY_MSG_SENSOR_READINGS) {
            check(h.sensorRelays - relaysBefore == (sensorReadings % RELAY_SENSOR_EVERY == 0 ? 1u : 0u));
            ++sensorReadings;
        }
    }
    check(odometryFromBus[0] == h.odometryToPc[0] + unit.odometry.distance_mm);
    check(odometryFromBus[1] == h.odometryToPc[1] + unit.odometry.rotation_deg);
    check(h.healthReports <= h.now / COMM_BUS_HEALTH_PERIOD_MS);
    return 0;
}
