#include "link/pending_events.hpp"

#include <algorithm>
#include <iterator>

namespace ronny::link {

bool PendingEvents::add(std::vector<recording::TimedEvent> &events, int64_t receivedBytes)
{
    std::lock_guard<std::mutex> lock(mutex_);
    receivedBytes_ += receivedBytes;
    const std::size_t room = kMaxWaiting - std::min(kMaxWaiting, events_.size());
    const std::size_t kept = std::min(room, events.size());
    std::move(events.begin(), events.begin() + static_cast<std::ptrdiff_t>(kept), std::back_inserter(events_));
    dropped_ += events.size() - kept;
    events.clear();
    if (wakeupPending_)
        return false;
    wakeupPending_ = true;
    return true;
}

DecodedBatch PendingEvents::take(bool &more)
{
    std::lock_guard<std::mutex> lock(mutex_);
    DecodedBatch batch;
    const std::size_t count = std::min(kMaxTaken, events_.size());
    batch.events.reserve(count);
    std::move(events_.begin(), events_.begin() + static_cast<std::ptrdiff_t>(count), std::back_inserter(batch.events));
    events_.erase(events_.begin(), events_.begin() + static_cast<std::ptrdiff_t>(count));
    batch.receivedBytes = receivedBytes_;
    batch.droppedEvents = static_cast<int64_t>(dropped_);
    receivedBytes_ = 0;
    dropped_ = 0;
    more = !events_.empty();
    wakeupPending_ = more;
    return batch;
}

} // namespace ronny::link
