// What a link thread hands to the GUI thread: the events decoded from one
// chunk of received bytes, in stream order.
#ifndef RONNY_LINK_DECODED_BATCH_HPP
#define RONNY_LINK_DECODED_BATCH_HPP

#include <QMetaType>
#include <cstdint>
#include <vector>

#include "protocol/ronny_message.hpp"

namespace ronny::link {

struct DecodedBatch {
    std::vector<ronny::Event> events;
    int64_t bytes = 0;          // received bytes that produced these events
    int64_t receivedAtNs = 0;   // monotonicNs() when the chunk was read
};

// Registers the queued-signal types of the link layer with Qt's meta-type
// system; called once by every Link constructor (cheap after the first).
void registerLinkMetaTypes();

} // namespace ronny::link

Q_DECLARE_METATYPE(ronny::link::DecodedBatch)

#endif
