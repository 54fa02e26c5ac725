#include "recording/coalescing_writer.hpp"

namespace ronny::recording {

bool CoalescingWriter::append(Direction direction, uint64_t timeUs, const uint8_t *data, std::size_t length)
{
    if (length == 0)
        return true;
    const bool joins = !pending_.empty() && direction == direction_ && timeUs >= firstUs_ &&
                       timeUs - firstUs_ < kMaxSpanUs && pending_.size() + length <= kMaxBytes;
    if (!joins && !flush())
        return false;
    if (pending_.empty()) {
        direction_ = direction;
        firstUs_ = timeUs;
    }
    pending_.insert(pending_.end(), data, data + length);
    // A chunk longer than a record goes out at once (the writer splits it).
    return pending_.size() < kMaxBytes || flush();
}

bool CoalescingWriter::flushDue(uint64_t nowUs)
{
    if (pending_.empty() || nowUs < firstUs_ + kMaxSpanUs)
        return true;
    return flush();
}

bool CoalescingWriter::flush()
{
    if (pending_.empty())
        return true;
    const bool written = writer_.appendAt(direction_, firstUs_, pending_.data(), pending_.size());
    pending_.clear();
    return written;
}

} // namespace ronny::recording
