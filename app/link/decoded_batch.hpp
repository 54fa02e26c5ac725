// What a link hands the station: the events decoded from one chunk of bytes
// that crossed it (received from the robot or sent to it), in stream order,
// each with its direction and session time. Live links and replays deliver
// the same thing, so the station cannot tell them apart.
#ifndef RONNY_LINK_DECODED_BATCH_HPP
#define RONNY_LINK_DECODED_BATCH_HPP

#include <QMetaType>
#include <cstdint>
#include <vector>

#include "recording/timed_event.hpp"

namespace ronny::link {

struct DecodedBatch {
    std::vector<recording::TimedEvent> events;
    int64_t receivedBytes = 0; // received bytes that produced these events
    int64_t droppedEvents = 0; // events decoded but not delivered: the GUI thread fell behind
};

// Registers the queued-signal types of the link layer with Qt's meta-type
// system; called once by every Link constructor (cheap after the first).
void registerLinkMetaTypes();

} // namespace ronny::link

Q_DECLARE_METATYPE(ronny::link::DecodedBatch)

#endif
