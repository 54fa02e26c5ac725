#include "emu/pc_serial_line.hpp"

#include <algorithm>

namespace ronny::emu {

PcSerialLine::PcSerialLine(Chip &chip, Gpio &gpio, Pin robotRxd, Pin robotTxd, uint32_t baud)
    : chip_(chip), gpio_(gpio), rxd_(robotRxd), txd_(robotTxd), baud_(baud)
{
    gpio_.drive(rxd_, Drive::High); // an idle line
    gpio_.listen([this](Pin pin, bool level, uint64_t cycle) {
        if (pin == txd_)
            txdChanged(level, cycle);
    });
}

SimTime PcSerialLine::bitTime(int bits) const
{
    return static_cast<SimTime>((static_cast<int64_t>(bits) * sim::kSecond + baud_ / 2) / baud_);
}

size_t PcSerialLine::backlog(SimTime now) const
{
    if (lineFreeAt_ <= now)
        return 0;
    return static_cast<size_t>((lineFreeAt_ - now + bitTime(10) - 1) / bitTime(10));
}

size_t PcSerialLine::write(const uint8_t *bytes, size_t length, SimTime now, size_t limit)
{
    size_t taken = 0;
    for (size_t i = 0; i < length && backlog(now) < limit; ++i, ++taken) {
        const SimTime begin = std::max(now, lineFreeAt_);
        const uint8_t byte = bytes[i];
        for (int bit = 0; bit < 10; ++bit) {
            const bool level = bit == 0 ? false : (bit == 9 ? true : ((byte >> (bit - 1)) & 1));
            chip_.atTime(begin + bitTime(bit), [this, level] { gpio_.drive(rxd_, level ? Drive::High : Drive::Low); });
        }
        lineFreeAt_ = begin + bitTime(10);
        ++bytesSent_;
    }
    return taken;
}

std::vector<SerialByte> PcSerialLine::read()
{
    std::vector<SerialByte> bytes;
    bytes.swap(arrived_);
    return bytes;
}

void PcSerialLine::txdChanged(bool level, uint64_t cycle)
{
    if (receiving_ || level)
        return;
    receiving_ = true;
    startAt_ = chip_.timeOfCycle(cycle);
    shift_ = 0;
    chip_.atTime(startAt_ + bitTime(1) / 2, [this] { sample(0); });
}

void PcSerialLine::sample(int index)
{
    const bool level = gpio_.level(txd_);
    if (index == 0 && level) {
        receiving_ = false; // not a start bit
        return;
    }
    if (index >= 1 && index <= 8 && level)
        shift_ = static_cast<uint8_t>(shift_ | (1u << (index - 1)));
    if (index == 9) {
        receiving_ = false;
        if (!level)
            ++framingErrors_;
        arrived_.push_back({chip_.timeOfCycle(chip_.exactCycle()), shift_});
        ++bytesReceived_;
        return;
    }
    chip_.atTime(startAt_ + bitTime(index + 1) + bitTime(1) / 2, [this, index] { sample(index + 1); });
}

} // namespace ronny::emu
