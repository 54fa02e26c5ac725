// USART0 of the ATmega1284P in asynchronous mode, on its pins: TXD (PD1)
// carries every frame bit by bit at the baud rate UBRR0 and U2X0 give
// (start bit, 5-9 data bits LSB first, parity, 1-2 stop bits); the receiver
// finds the start bit's falling edge on RXD (PD0), samples each bit at its
// middle with its own baud rate, and checks the stop bit (FE) and parity
// (UPE). The transmit buffer with UDRE, the shift register with TXC, the
// two-byte receive buffer with RXC and DOR, and the three interrupts. A
// mismatch of baud rates therefore garbles bytes as it would on the robot.
// Not modelled (warned): synchronous and SPI master modes, multi-processor
// address filtering.
#ifndef RONNY_EMU_USART_HPP
#define RONNY_EMU_USART_HPP

#include <cstdint>
#include <deque>
#include <memory>
#include <optional>

#include "emu/chip.hpp"
#include "emu/gpio.hpp"

namespace ronny::emu {

constexpr Pin kRxd0 = pins::pd(0);
constexpr Pin kTxd0 = pins::pd(1);

class Usart {
public:
    Usart(Chip &chip, Gpio &gpio);

    // CPU cycles per bit at the current setting.
    uint64_t bitCycles() const;
    uint32_t framesSent() const { return framesSent_; }
    uint32_t framesReceived() const { return framesReceived_; }
    uint32_t receiveErrors() const { return receiveErrors_; }

private:
    struct Received {
        uint16_t data;
        bool frameError, overrun, parityError;
    };
    int dataBits() const;
    int stopBits() const;
    int parityMode() const; // 0 none, 2 even, 3 odd
    bool txEnabled() const;
    bool rxEnabled() const;

    void installRegisters();
    void writeData(uint8_t value);
    uint8_t readData();
    uint8_t readStatus() const;
    void writeControlB(uint8_t value);
    void updateRequests();
    void startFrame();
    void finishFrame(uint64_t generation);
    void rxdChanged(bool level);
    void sampleBit(uint64_t generation, int index);

    Chip &chip_;
    Gpio &gpio_;
    std::unique_ptr<InterruptLine> rxComplete_, dataEmpty_, txComplete_;
    // Transmitter.
    std::optional<uint16_t> txBuffer_;
    bool shifting_ = false;
    uint64_t txGeneration_ = 0;
    uint32_t framesSent_ = 0;
    // Receiver.
    bool receiving_ = false;
    uint64_t rxGeneration_ = 0;
    uint64_t rxStart_ = 0;
    uint16_t rxShift_ = 0;
    int rxOnes_ = 0;
    bool rxParityBad_ = false;
    std::deque<Received> rxFifo_;
    bool overrunPending_ = false;
    uint32_t framesReceived_ = 0;
    uint32_t receiveErrors_ = 0;
};

} // namespace ronny::emu

#endif
