// Merges the chunks a link delivers into fewer, larger records: a chunk of a
// serial port is often a few bytes, and every record costs 15 bytes besides
// its data. Chunks of one direction join the pending record until it spans
// kMaxSpanUs of session time or holds kMaxBytes; a chunk of the other
// direction ends it first, so records stay in time order. A merged record
// carries the time of its first chunk.
//
// What is pending is not yet written: call flushDue() at least every
// kMaxSpanUs (the station does from a timer), and flush() at the end.
#ifndef RONNY_RECORDING_COALESCING_WRITER_HPP
#define RONNY_RECORDING_COALESCING_WRITER_HPP

#include <cstddef>
#include <cstdint>
#include <vector>

#include "recording/format.hpp"
#include "recording/writer.hpp"

namespace ronny::recording {

class CoalescingWriter {
public:
    static constexpr uint64_t kMaxSpanUs = 20000;
    static constexpr std::size_t kMaxBytes = format::kMaxRecordData;

    explicit CoalescingWriter(Writer &writer) : writer_(writer) {}

    // False when a write failed (see Writer::error()).
    bool append(Direction direction, uint64_t timeUs, const uint8_t *data, std::size_t length);
    // Writes the pending record when it is kMaxSpanUs old at session time `nowUs`.
    bool flushDue(uint64_t nowUs);
    bool flush();
    bool hasPending() const { return !pending_.empty(); }

private:
    Writer &writer_;
    Direction direction_ = Direction::Received;
    uint64_t firstUs_ = 0;
    std::vector<uint8_t> pending_;
};

} // namespace ronny::recording

#endif
