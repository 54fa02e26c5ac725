// The constants of the session file format (docs/recording-format.md is the
// full description). A file is its header followed by records; version 2
// stores the header twice in a row (two identical blocks), so that damage to
// one still leaves the session readable; version 1 stored it once:
//
//   header:  magic "RONNYREC" | u16 format version | u32 body length N |
//            N bytes of "key=value\n" text | u32 CRC-32 of version..body
//   record:  u8 kind ('R' received, 'T' sent) | u16 data length n |
//            u64 time in microseconds since the session start (monotonic) |
//            n data bytes | u32 CRC-32 of kind..data
//
// All integers are little-endian.
#ifndef RONNY_RECORDING_FORMAT_HPP
#define RONNY_RECORDING_FORMAT_HPP

#include <cstddef>
#include <cstdint>

namespace ronny::recording::format {

// The file's first bytes: what tells a recording from a raw byte stream.
constexpr char kMagic[] = {'R', 'O', 'N', 'N', 'Y', 'R', 'E', 'C'};
constexpr std::size_t kMagicSize = sizeof kMagic;

// Raised whenever the file layout changes; readers refuse newer versions.
// New header keys do not change it (readers ignore keys they do not know).
constexpr uint16_t kVersion = 2;
// The first version with the header's copy; readers still read version 1.
constexpr uint16_t kVersionWithHeaderCopy = 2;
constexpr uint16_t kOldestVersion = 1;
// How many magic bytes may differ for a file still to count as a recording
// (one flipped bit; a raw byte stream matching 7 of 8 is not to be expected).
constexpr std::size_t kMagicBytesMayDiffer = 1;

constexpr std::size_t kVersionSize = 2;
constexpr std::size_t kBodyLengthSize = 4;
constexpr std::size_t kCrcSize = 4;
// Bytes before the header body: magic, version, body length.
constexpr std::size_t kHeaderPrefixSize = kMagicSize + kVersionSize + kBodyLengthSize;
// A bound on the header text, so a damaged length cannot ask for gigabytes.
constexpr std::size_t kMaxHeaderBody = 64 * 1024;

// Record kinds: the first byte of every record, one per direction.
constexpr uint8_t kKindReceived = 'R'; // robot -> station
constexpr uint8_t kKindSent = 'T';     // station -> robot

constexpr std::size_t kKindSize = 1;
constexpr std::size_t kDataLengthSize = 2;
constexpr std::size_t kTimeSize = 8;
// Bytes of a record before its data.
constexpr std::size_t kRecordPrefixSize = kKindSize + kDataLengthSize + kTimeSize;
// Bytes of a record besides its data.
constexpr std::size_t kRecordOverhead = kRecordPrefixSize + kCrcSize;
// The most data bytes in one record; the writer splits longer chunks. Small,
// so that a damaged length field cannot hide many good records behind it.
constexpr std::size_t kMaxRecordData = 4096;

} // namespace ronny::recording::format

#endif
