// The PC's end of the communication unit's serial link (the Bluetooth
// module's UART, 115200 baud 8N1): a transmitter that puts the PC's bytes
// on the unit's RXD pin bit by bit, back to back, and a receiver that finds
// the start bits on the unit's TXD pin and samples each bit in its middle,
// as a PC's UART does. A byte reaches the PC when its stop bit has been
// sampled; a low stop bit counts as a framing error.
#ifndef RONNY_EMU_PC_SERIAL_LINE_HPP
#define RONNY_EMU_PC_SERIAL_LINE_HPP

#include <cstdint>
#include <vector>

#include "emu/chip.hpp"
#include "emu/gpio.hpp"

namespace ronny::emu {

struct SerialByte {
    SimTime at;    // when its stop bit was sampled
    uint8_t value;
};

class PcSerialLine {
public:
    PcSerialLine(Chip &chip, Gpio &gpio, Pin robotRxd, Pin robotTxd, uint32_t baud);

    // Sends bytes from `now` on (after those still on the wire); takes no
    // more than `limit` bytes waiting for the wire and returns how many it took.
    size_t write(const uint8_t *bytes, size_t length, SimTime now, size_t limit = kMaxBacklog);
    // Bytes written but not yet sent completely.
    size_t backlog(SimTime now) const;
    // The PC's own send buffer: a byte time is 86.8 us, so this is 5.6 ms.
    static constexpr size_t kMaxBacklog = 64;
    // Takes what has arrived.
    std::vector<SerialByte> read();

    uint64_t bytesSent() const { return bytesSent_; }
    uint64_t bytesReceived() const { return bytesReceived_; }
    uint32_t framingErrors() const { return framingErrors_; }
    SimTime bitTime(int bits) const;

private:
    void txdChanged(bool level, uint64_t cycle);
    void sample(int index);

    Chip &chip_;
    Gpio &gpio_;
    Pin rxd_, txd_;
    uint32_t baud_;
    SimTime lineFreeAt_ = 0;
    bool receiving_ = false;
    SimTime startAt_ = 0;
    uint8_t shift_ = 0;
    std::vector<SerialByte> arrived_;
    uint64_t bytesSent_ = 0, bytesReceived_ = 0;
    uint32_t framingErrors_ = 0;
};

} // namespace ronny::emu

#endif
