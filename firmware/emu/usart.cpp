#include "emu/usart.hpp"

namespace ronny::emu {

namespace {
constexpr uint8_t bit(int position) { return static_cast<uint8_t>(1u << position); }
constexpr size_t kReceiveBuffer = 2;
} // namespace

Usart::Usart(Chip &chip, Gpio &gpio)
    : chip_(chip), gpio_(gpio),
      rxComplete_(std::make_unique<InterruptLine>(chip, mega::vector::kUsart0Rx, RegisterBit{mega::kUcsr0b, mega::kRxcie},
                                                  RegisterBit{})),
      dataEmpty_(std::make_unique<InterruptLine>(chip, mega::vector::kUsart0Udre,
                                                 RegisterBit{mega::kUcsr0b, mega::kUdrie}, RegisterBit{})),
      txComplete_(std::make_unique<InterruptLine>(chip, mega::vector::kUsart0Tx, RegisterBit{mega::kUcsr0b, mega::kTxcie},
                                                  RegisterBit{mega::kUcsr0a, mega::kTxc}))
{
    // The datasheet's reset values (simavr's own UART module, replaced
    // here, leaves TXEN set after its reset).
    for (mega::Address address : {mega::kUcsr0a, mega::kUcsr0b, mega::kUbrr0l, mega::kUbrr0h})
        chip_.reg(address) = 0;
    chip_.reg(mega::kUcsr0c) = 0x06; // 8 data bits
    installRegisters();
    gpio_.listen([this](Pin pin, bool level, uint64_t) {
        if (pin == kRxd0)
            rxdChanged(level);
    });
    updateRequests();
}

void Usart::installRegisters()
{
    chip_.onRead(mega::kUdr0, [this] { return readData(); });
    chip_.onWrite(mega::kUdr0, [this](uint8_t value) { writeData(value); });
    chip_.onRead(mega::kUcsr0a, [this] { return readStatus(); });
    chip_.onWrite(mega::kUcsr0a, [this](uint8_t value) {
        if (value & bit(mega::kTxc))
            txComplete_->clear();
        uint8_t &status = chip_.reg(mega::kUcsr0a);
        status = static_cast<uint8_t>((status & bit(mega::kTxc)) | (value & (bit(mega::kU2x) | bit(mega::kMpcm))));
        if (value & bit(mega::kMpcm))
            chip_.warn("the USART's multi-processor mode is not emulated");
    });
    chip_.onRead(mega::kUcsr0b, [this] { return chip_.reg(mega::kUcsr0b); });
    chip_.onWrite(mega::kUcsr0b, [this](uint8_t value) { writeControlB(value); });
    for (mega::Address address : {mega::kUcsr0c, mega::kUbrr0l, mega::kUbrr0h}) {
        chip_.onRead(address, [this, address] { return chip_.reg(address); });
        chip_.onWrite(address, [this, address](uint8_t value) {
            chip_.reg(address) = address == mega::kUbrr0h ? static_cast<uint8_t>(value & 0x0F) : value;
            if (address == mega::kUcsr0c && (value >> mega::kUmsel0) != 0)
                chip_.warn("the USART's synchronous and SPI modes are not emulated");
        });
    }
}

uint64_t Usart::bitCycles() const
{
    const uint64_t ubrr = static_cast<uint64_t>(chip_.reg(mega::kUbrr0l) | (chip_.reg(mega::kUbrr0h) << 8));
    const bool doubleSpeed = chip_.reg(mega::kUcsr0a) & bit(mega::kU2x);
    return (ubrr + 1) * (doubleSpeed ? 8 : 16);
}

int Usart::dataBits() const
{
    const int size = ((chip_.reg(mega::kUcsr0c) >> mega::kUcsz0) & 3) | ((chip_.reg(mega::kUcsr0b) & bit(mega::kUcsz2)) ? 4 : 0);
    return size == 7 ? 9 : (size < 4 ? 5 + size : 8);
}

int Usart::stopBits() const { return (chip_.reg(mega::kUcsr0c) & bit(mega::kUsbs)) ? 2 : 1; }
int Usart::parityMode() const { return (chip_.reg(mega::kUcsr0c) >> mega::kUpm0) & 3; }
bool Usart::txEnabled() const { return chip_.reg(mega::kUcsr0b) & bit(mega::kTxen); }
bool Usart::rxEnabled() const { return chip_.reg(mega::kUcsr0b) & bit(mega::kRxen); }

uint8_t Usart::readStatus() const
{
    uint8_t status = static_cast<uint8_t>(chip_.reg(mega::kUcsr0a) & (bit(mega::kTxc) | bit(mega::kU2x) | bit(mega::kMpcm)));
    if (!txBuffer_)
        status |= bit(mega::kUdre);
    if (!rxFifo_.empty()) {
        status |= bit(mega::kRxc);
        const Received &head = rxFifo_.front();
        status |= static_cast<uint8_t>((head.frameError ? bit(mega::kFe) : 0) | (head.overrun ? bit(mega::kDor) : 0) |
                                       (head.parityError ? bit(mega::kUpe) : 0));
    }
    return status;
}

void Usart::updateRequests()
{
    rxComplete_->setRequest(!rxFifo_.empty());
    dataEmpty_->setRequest(!txBuffer_);
}

void Usart::writeControlB(uint8_t value)
{
    const bool wasTx = txEnabled(), wasRx = rxEnabled();
    uint8_t &control = chip_.reg(mega::kUcsr0b);
    control = static_cast<uint8_t>((value & ~bit(mega::kRxb8)) | (control & bit(mega::kRxb8)));
    if (txEnabled() != wasTx)
        gpio_.takeOver(kTxd0, txEnabled(), true, true); // an idle line is high
    if (rxEnabled() != wasRx) {
        gpio_.forceInput(kRxd0, rxEnabled());
        if (!rxEnabled()) {
            ++rxGeneration_;
            receiving_ = false;
            rxFifo_.clear(); // disabling the receiver flushes its buffer
        }
    }
    updateRequests();
    txComplete_->refresh();
}

// ---- transmitter -------------------------------------------------------------

void Usart::writeData(uint8_t value)
{
    if (txBuffer_ || !txEnabled())
        return; // the datasheet: UDR may only be written while UDRE is set
    uint16_t data = value;
    if (dataBits() == 9 && (chip_.reg(mega::kUcsr0b) & bit(mega::kTxb8)))
        data |= 0x100;
    txBuffer_ = data;
    if (!shifting_)
        startFrame();
    updateRequests();
}

void Usart::startFrame()
{
    const uint16_t data = *txBuffer_;
    txBuffer_.reset();
    shifting_ = true;
    const uint64_t bitTime = bitCycles(), begin = chip_.exactCycle();
    const int bits = dataBits(), parity = parityMode(), stops = stopBits();
    // The frame's levels, start bit first.
    std::vector<bool> levels{false};
    int ones = 0;
    for (int i = 0; i < bits; ++i) {
        const bool one = (data >> i) & 1;
        ones += one ? 1 : 0;
        levels.push_back(one);
    }
    if (parity >= 2)
        levels.push_back(parity == 3 ? (ones % 2 == 0) : (ones % 2 == 1));
    for (int i = 0; i < stops; ++i)
        levels.push_back(true);
    const uint64_t generation = ++txGeneration_;
    for (size_t i = 0; i < levels.size(); ++i) {
        const bool level = levels[i];
        chip_.at(begin + i * bitTime, [this, generation, level] {
            if (generation == txGeneration_ && txEnabled())
                gpio_.takeOver(kTxd0, true, level, true);
        });
    }
    chip_.at(begin + levels.size() * bitTime, [this, generation] { finishFrame(generation); });
    updateRequests();
}

void Usart::finishFrame(uint64_t generation)
{
    if (generation != txGeneration_)
        return;
    shifting_ = false;
    ++framesSent_;
    if (txBuffer_ && txEnabled()) {
        startFrame();
    } else {
        txComplete_->raise();
    }
}

// ---- receiver ----------------------------------------------------------------

void Usart::rxdChanged(bool level)
{
    if (!rxEnabled() || receiving_ || level)
        return;
    // A falling edge on an idle line: a start bit, if it is still low at its middle.
    receiving_ = true;
    rxStart_ = chip_.exactCycle();
    rxShift_ = 0;
    rxOnes_ = 0;
    rxParityBad_ = false;
    const uint64_t generation = ++rxGeneration_;
    chip_.at(rxStart_ + bitCycles() / 2, [this, generation] { sampleBit(generation, 0); });
}

// Bit `index` of the frame (0 the start bit) at its middle.
void Usart::sampleBit(uint64_t generation, int index)
{
    if (generation != rxGeneration_)
        return;
    const bool level = gpio_.level(kRxd0);
    const int bits = dataBits();
    const bool withParity = parityMode() >= 2;
    const int stopIndex = 1 + bits + (withParity ? 1 : 0);
    if (index == 0 && level) {
        receiving_ = false; // a glitch, not a start bit
        return;
    }
    if (index >= 1 && index <= bits) {
        if (level) {
            rxShift_ = static_cast<uint16_t>(rxShift_ | (1u << (index - 1)));
            ++rxOnes_;
        }
    } else if (withParity && index == bits + 1) {
        const bool expected = parityMode() == 3 ? (rxOnes_ % 2 == 0) : (rxOnes_ % 2 == 1);
        rxParityBad_ = level != expected;
    } else if (index == stopIndex) {
        receiving_ = false;
        ++framesReceived_;
        const bool frameError = !level;
        if (frameError || rxParityBad_)
            ++receiveErrors_;
        if (rxFifo_.size() >= kReceiveBuffer) {
            overrunPending_ = true; // the buffer is full: this byte is lost
            ++receiveErrors_;
        } else {
            rxFifo_.push_back({rxShift_, frameError, overrunPending_, rxParityBad_});
            overrunPending_ = false;
        }
        updateRequests();
        // A line that stays low after a bad stop bit starts no new frame
        // until it has gone high again.
        return;
    }
    chip_.at(rxStart_ + bitCycles() / 2 + static_cast<uint64_t>(index + 1) * bitCycles(),
             [this, generation, index] { sampleBit(generation, index + 1); });
}

uint8_t Usart::readData()
{
    if (rxFifo_.empty())
        return 0;
    const Received head = rxFifo_.front();
    rxFifo_.pop_front();
    uint8_t &control = chip_.reg(mega::kUcsr0b);
    control = static_cast<uint8_t>((head.data & 0x100) ? control | bit(mega::kRxb8) : control & ~bit(mega::kRxb8));
    updateRequests();
    return static_cast<uint8_t>(head.data);
}

} // namespace ronny::emu
