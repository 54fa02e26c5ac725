// What a recording holds: records of bytes with their direction and time,
// and reports of damage found while reading one.
#ifndef RONNY_RECORDING_RECORD_HPP
#define RONNY_RECORDING_RECORD_HPP

#include <cstdint>
#include <string>
#include <vector>

namespace ronny::recording {

enum class Direction : uint8_t {
    Received, // rx: robot (or simulator) -> station
    Sent      // tx: station -> robot
};

// "rx" or "tx", as `ronny decode` prints it.
const char *directionName(Direction direction);

// One chunk of bytes as the link delivered or sent it.
struct Record {
    Direction direction = Direction::Received;
    uint64_t timeUs = 0;        // microseconds since the session start (monotonic clock)
    std::vector<uint8_t> bytes; // 1 to format::kMaxRecordData bytes
    uint64_t fileOffset = 0;    // where the record starts in the file
    bool followsDamage = false; // damaged bytes lie between the previous record and this one
};

// A stretch of a file that could not be read. Everything before `offset` was
// read; reading resumed at offset + length (the end of the file when the
// damage runs to the end).
struct Damage {
    uint64_t offset = 0; // byte offset in the file where the damage starts
    uint64_t length = 0; // bytes skipped
    std::string reason;  // "checksum mismatch", "file ends inside a record", ...
};

// One line for people: "damaged at byte 1234 (15 bytes skipped): checksum mismatch".
std::string describe(const Damage &damage);

} // namespace ronny::recording

#endif
