// The communication unit's UART to the Bluetooth module: 115200 baud 8N1,
// so every byte takes ten bit times in each direction. Robot -> PC goes
// through a transmit ring of the firmware's byte_ring type (as on the chip);
// PC -> robot bytes wait in the PC's own buffer and arrive one byte time
// apart.
#ifndef RONNY_SIM_UART_LINK_HPP
#define RONNY_SIM_UART_LINK_HPP

#include <cstddef>
#include <cstdint>
#include <deque>
#include <vector>

#include "sim/sim_time.hpp"

extern "C" {
#include "core/bus/byte_ring.h"
}

namespace ronny::sim {

constexpr int kUartBaud = 115200;
// Start bit, 8 data bits, stop bit.
constexpr SimTime kUartByteTime = (10 * kSecond + kUartBaud / 2) / kUartBaud;
// The transmit ring's storage (it holds one byte less).
constexpr int kUartTxRingSize = 128;

class UartLink {
public:
    UartLink();
    UartLink(const UartLink &) = delete;
    UartLink &operator=(const UartLink &) = delete;

    // The comm unit's uart_write: all bytes or none, as comm_unit.h asks.
    bool robotWrite(const uint8_t *bytes, uint8_t length);
    // Bytes the PC sends, in order.
    void pcWrite(const uint8_t *bytes, size_t length);

    // The next moment a byte finishes on either wire (kNever when idle).
    SimTime nextEvent(SimTime now) const;

    // Finishes the bytes due by `now`: robot -> PC bytes are appended to the
    // PC side, PC -> robot bytes to `toRobot`. Starts the following bytes.
    void advance(SimTime now, std::vector<uint8_t> &toRobot);

    // Takes what has reached the PC so far.
    std::vector<uint8_t> pcRead();

    uint32_t txOverflows() const { return ring_.overflows; }
    uint64_t bytesToPc() const { return bytesToPc_; }

private:
    void startTx(SimTime now);
    void startRx(SimTime now);

    uint8_t storage_[kUartTxRingSize];
    byte_ring ring_;
    bool txActive_ = false;
    uint8_t txByte_ = 0;
    SimTime txEndsAt_ = 0;
    std::deque<uint8_t> pcPending_;
    bool rxActive_ = false;
    uint8_t rxByte_ = 0;
    SimTime rxEndsAt_ = 0;
    std::vector<uint8_t> toPc_;
    uint64_t bytesToPc_ = 0;
};

} // namespace ronny::sim

#endif
