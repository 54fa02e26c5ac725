// A short scripted session of a robot and a station, as the bytes a serial
// link would carry: the source of resources/recordings/sample-session.ronnyrec.
#ifndef RONNY_TESTS_SUPPORT_SAMPLE_SESSION_HPP
#define RONNY_TESTS_SUPPORT_SAMPLE_SESSION_HPP

#include <cstdint>
#include <vector>

#include "recording/record.hpp"
#include "recording/session_header.hpp"

namespace ronny::recording::sample {

struct Chunk {
    Direction direction;
    uint64_t timeUs;
    std::vector<uint8_t> bytes;
};

// About 20 s: manual driving with tuning commands, then an autonomous run
// that maps squares and walls, finds the tape and the goal. Sensor relays at
// 5 Hz include out-of-range readings; some frames arrive split over two
// chunks and some chunks hold two frames, as a serial port delivers them.
std::vector<Chunk> sessionChunks();

// The header the sample file carries (fixed start time and link settings).
SessionHeader sessionHeader();

} // namespace ronny::recording::sample

#endif
