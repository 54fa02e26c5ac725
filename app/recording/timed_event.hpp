// One decoded message or decoder error of a session with where it went and
// when: the unit in which live links and replays hand the station what
// crossed the link, and in which a recording is decoded.
#ifndef RONNY_RECORDING_TIMED_EVENT_HPP
#define RONNY_RECORDING_TIMED_EVENT_HPP

#include <cstdint>

#include "protocol/ronny_message.hpp"
#include "recording/record.hpp"

namespace ronny::recording {

struct TimedEvent {
    Direction direction = Direction::Received;
    uint64_t timeUs = 0; // session time of the record (or chunk) holding the header byte
    Event event;         // event.offset counts bytes of its direction's stream
};

} // namespace ronny::recording

#endif
