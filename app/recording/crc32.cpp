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

} // namespace

uint32_t crc32(const uint8_t *data, std::size_t length)
{
    static const std::array<uint32_t, 256> table = makeTable();
    uint32_t crc = 0xFFFFFFFFu;
    for (std::size_t i = 0; i < length; ++i)
        crc = table[(crc ^ data[i]) & 0xFFu] ^ (crc >> 8);
    return crc ^ 0xFFFFFFFFu;
}

} // namespace ronny::recording
