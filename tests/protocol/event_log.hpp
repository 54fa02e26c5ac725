// Test helpers: run the C streaming decoder over a byte vector (whole, in
// given chunks, or byte by byte) and keep a comparable copy of every event.
#ifndef RONNY_TESTS_EVENT_LOG_HPP
#define RONNY_TESTS_EVENT_LOG_HPP

#include <cstdint>
#include <ostream>
#include <string>
#include <vector>

#include "protocol/ronny_protocol.h"

namespace ronny::test {

using Bytes = std::vector<uint8_t>;

// A copy of a ronny_event that outlives the callback.
struct LoggedEvent {
    int kind = RONNY_EVENT_MESSAGE;
    int error = 0;
    uint8_t header = 0;
    uint64_t offset = 0;
    Bytes frame;             // the event's raw bytes
    ronny_message message{}; // meaningful for messages only
};

bool operator==(const LoggedEvent &a, const LoggedEvent &b);
inline bool operator!=(const LoggedEvent &a, const LoggedEvent &b) { return !(a == b); }
void PrintTo(const LoggedEvent &event, std::ostream *out);

// Field-by-field equality of two decoded messages (by payload shape).
bool messagesEqual(const ronny_message &a, const ronny_message &b);
std::string describeMessage(const ronny_message &message);

// A ronny_event_fn that appends a LoggedEvent to the std::vector<LoggedEvent>
// its context points to.
void logEvent(void *context, const ronny_event *event);

struct DecodeResult {
    std::vector<LoggedEvent> events;
    ronny_decoder_counters counters{};
};

// Feeds the stream in chunks of the given sizes (the rest in one last chunk),
// then finishes.
DecodeResult decodeInChunks(ronny_dialect dialect, const Bytes &stream,
                            const std::vector<size_t> &chunkSizes);
DecodeResult decodeWhole(ronny_dialect dialect, const Bytes &stream);
DecodeResult decodeByteByByte(ronny_dialect dialect, const Bytes &stream);

// What an event is, in short: for checking resync sequences.
struct Seen {
    bool isError;
    int what; // ronny_msg_id for a message, ronny_error_kind for an error
    uint64_t offset;
    uint8_t header;
};
bool operator==(const Seen &a, const Seen &b);
void PrintTo(const Seen &seen, std::ostream *out);
Seen message(ronny_msg_id id, uint64_t offset, uint8_t header);
Seen error(ronny_error_kind kind, uint64_t offset, uint8_t header);
std::vector<Seen> summarize(const std::vector<LoggedEvent> &events);

// Bytes an event accounts for: a message or a truncated frame its bytes, an
// unknown header or an invalid frame only its header byte (the rest of an
// invalid frame is scanned again).
size_t bytesAccountedFor(const LoggedEvent &event);

} // namespace ronny::test

#endif
