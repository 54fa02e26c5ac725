// CRC-32 (the IEEE 802.3 polynomial, as zlib and PNG use it) over a byte
// range. Every header and record of a recording carries one, so damage inside
// a file is recognised instead of being replayed as wrong bytes.
#ifndef RONNY_RECORDING_CRC32_HPP
#define RONNY_RECORDING_CRC32_HPP

#include <cstddef>
#include <cstdint>
#include <vector>

namespace ronny::recording {

// The CRC of data[0..length); crc32 of "123456789" is 0xCBF43926.
uint32_t crc32(const uint8_t *data, std::size_t length);

// The CRC of any stretch of a buffer in constant time, from the CRC register
// after each byte of it: what lets the reader try a record at every offset of
// a damaged stretch without running the CRC over each candidate's bytes.
class RunningCrc {
public:
    // Appends bytes: one register value more per byte.
    void append(const uint8_t *data, std::size_t length);
    // Forgets the first `count` bytes (the registers stay valid for the rest).
    void dropFront(std::size_t count);
    // crc32() of bytes [from, to) of those appended and not dropped, for a
    // stretch of at most kMaxSpan bytes.
    uint32_t crcOf(std::size_t from, std::size_t to) const;
    void clear() { registers_.assign(1, 0); }

    static constexpr std::size_t kMaxSpan = 8192;

private:
    // registers_[i]: the register (zero start, no final xor) after the byte
    // before index i; registers_[0] is the register before the first byte kept.
    std::vector<uint32_t> registers_{0};
};

} // namespace ronny::recording

#endif
