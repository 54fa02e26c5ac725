// Streams for the decoder tests, built with the generated encoders so they
// follow the table, plus deliberate corruption of each resync kind.
#ifndef RONNY_TESTS_SAMPLE_STREAMS_HPP
#define RONNY_TESTS_SAMPLE_STREAMS_HPP

#include "tests/protocol/event_log.hpp"

namespace ronny::test {

// Every golden vector valid in the dialect, one after the other.
Bytes goldenStream(ronny_dialect dialect);

// A robot -> PC stream as the communication unit would send it (sensor
// relays, odometry, positions, mapped squares, mode changes), with an
// unknown byte, an out-of-range coordinate frame and a truncated frame at
// the end, so every event kind occurs.
Bytes mixedStream(ronny_dialect dialect);

} // namespace ronny::test

#endif
