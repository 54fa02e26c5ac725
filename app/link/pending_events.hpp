// Decoded events on their way from the link thread to the GUI thread. The
// link thread adds the events of every chunk; the GUI thread takes them in
// slices when it gets to it. However fast bytes come, and however long the
// GUI thread is busy, what waits is bounded: beyond kMaxWaiting events, new
// events are dropped and counted (the session recording, written on the link
// thread, still keeps every byte). All chunks that arrive while the GUI
// thread is busy are merged, so the GUI thread is woken once, not per chunk.
#ifndef RONNY_LINK_PENDING_EVENTS_HPP
#define RONNY_LINK_PENDING_EVENTS_HPP

#include <cstddef>
#include <cstdint>
#include <deque>
#include <mutex>
#include <vector>

#include "link/decoded_batch.hpp"

namespace ronny::link {

class PendingEvents {
public:
    // About 5 MB of events; at the robot's link rate the GUI thread empties
    // this within a frame, so only a flood (a fast pty, a USB adapter at a
    // high baud rate) ever reaches it.
    static constexpr std::size_t kMaxWaiting = 50000;
    // The most events the GUI thread takes at once, so that applying them
    // stays well under a frame and input and painting go on during a flood
    // (4,000 left gaps of 250 ms under flood_bench; docs/performance.md).
    static constexpr std::size_t kMaxTaken = 1000;

    // Link thread. True when the GUI thread must be woken (nothing was
    // waiting before, or it had taken everything).
    bool add(std::vector<recording::TimedEvent> &events, int64_t receivedBytes);

    // GUI thread: the oldest events (at most kMaxTaken) with the received
    // bytes and the drops since the last take. `more` tells whether events
    // are still waiting (then take again later).
    DecodedBatch take(bool &more);

private:
    std::mutex mutex_;
    std::deque<recording::TimedEvent> events_;
    int64_t receivedBytes_ = 0;
    uint64_t dropped_ = 0;
    bool wakeupPending_ = false;
};

} // namespace ronny::link

#endif
