#include "recording/crc32.hpp"

#include <array>

namespace ronny::recording {
namespace {

// Reflected polynomial of CRC-32/IEEE.
constexpr uint32_t kPolynomial = 0xEDB88320u;

// One table entry per byte value: the CRC of that byte alone.
std::array<uint32_t, 256> makeTable()
{
    std::array<uint32_t, 256> table{};
    for (uint32_t value = 0; value < table.size(); ++value) {
        uint32_t crc = value;
        for (int bit = 0; bit < 8; ++bit)
            crc = (crc & 1u) ? (crc >> 1) ^ kPolynomial : crc >> 1;
        table[value] = crc;
    }
    return table;
}

const std::array<uint32_t, 256> &table()
{
    static const std::array<uint32_t, 256> entries = makeTable();
    return entries;
}

uint32_t step(const std::array<uint32_t, 256> &entries, uint32_t crc, uint8_t byte)
{
    return entries[(crc ^ byte) & 0xFFu] ^ (crc >> 8);
}

// Product of two polynomials modulo the CRC polynomial, in the reflected bit
// order the register uses (bit 31 is x^0).
uint32_t multiplyModPolynomial(uint32_t a, uint32_t b)
{
    uint32_t product = 0;
    for (uint32_t bit = 0x80000000u; bit != 0; bit >>= 1) {
        if (a & bit)
            product ^= b;
        b = (b & 1u) ? (b >> 1) ^ kPolynomial : b >> 1;
    }
    return product;
}

// x^(8n) for n zero bytes: running a register over n zero bytes multiplies it by this.
const std::vector<uint32_t> &zeroBytePowers()
{
    static const std::vector<uint32_t> powers = [] {
        std::vector<uint32_t> table(RunningCrc::kMaxSpan + 1);
        table[0] = 0x80000000u;
        for (std::size_t n = 1; n < table.size(); ++n)
            table[n] = multiplyModPolynomial(table[n - 1], 0x80000000u >> 8);
        return table;
    }();
    return powers;
}

} // namespace

uint32_t crc32(const uint8_t *data, std::size_t length)
{
    const auto &entries = table();
    uint32_t crc = 0xFFFFFFFFu;
    for (std::size_t i = 0; i < length; ++i)
        crc = step(entries, crc, data[i]);
    return crc ^ 0xFFFFFFFFu;
}

void RunningCrc::append(const uint8_t *data, std::size_t length)
{
    registers_.reserve(registers_.size() + length);
    const auto &entries = table();
    uint32_t crc = registers_.back();
    for (std::size_t i = 0; i < length; ++i)
        registers_.push_back(crc = step(entries, crc, data[i]));
}

void RunningCrc::dropFront(std::size_t count)
{
    registers_.erase(registers_.begin(), registers_.begin() + static_cast<std::ptrdiff_t>(count));
}

uint32_t RunningCrc::crcOf(std::size_t from, std::size_t to) const
{
    // The register after [from, to) started from R is R * x^(8n) + (the same
    // bytes from zero), so the stretch from the usual start value ~0 is
    // registers_[to] + (registers_[from] + ~0) * x^(8n), then the final xor.
    const uint32_t shifted = multiplyModPolynomial(registers_[from] ^ 0xFFFFFFFFu, zeroBytePowers()[to - from]);
    return registers_[to] ^ shifted ^ 0xFFFFFFFFu;
}

} // namespace ronny::recording
