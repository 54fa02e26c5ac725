// Little-endian integers in a byte buffer: every integer of the recording
// format is stored this way, whatever the machine's own byte order.
#ifndef RONNY_RECORDING_BYTE_ORDER_HPP
#define RONNY_RECORDING_BYTE_ORDER_HPP

#include <cstddef>
#include <cstdint>
#include <vector>

namespace ronny::recording {

// Appends the low `bytes` bytes of value, least significant first.
inline void putLittleEndian(std::vector<uint8_t> &out, uint64_t value, std::size_t bytes)
{
    for (std::size_t i = 0; i < bytes; ++i)
        out.push_back(static_cast<uint8_t>(value >> (8 * i)));
}

// Reads `bytes` bytes (at most 8) at data, least significant first.
inline uint64_t getLittleEndian(const uint8_t *data, std::size_t bytes)
{
    uint64_t value = 0;
    for (std::size_t i = 0; i < bytes; ++i)
        value |= static_cast<uint64_t>(data[i]) << (8 * i);
    return value;
}

} // namespace ronny::recording

#endif
