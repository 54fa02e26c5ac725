// CRC-32 (the IEEE 802.3 polynomial, as zlib and PNG use it) over a byte
// range. Every header and record of a recording carries one, so damage inside
// a file is recognised instead of being replayed as wrong bytes.
#ifndef RONNY_RECORDING_CRC32_HPP
#define RONNY_RECORDING_CRC32_HPP

#include <cstddef>
#include <cstdint>

namespace ronny::recording {

// The CRC of data[0..length); crc32 of "123456789" is 0xCBF43926.
uint32_t crc32(const uint8_t *data, std::size_t length);

} // namespace ronny::recording

#endif
