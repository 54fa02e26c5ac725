#include "recording/timed_decoder.hpp"

namespace ronny::recording {

TimedDecoder::TimedDecoder(ronny_dialect dialect) : received_(dialect), sent_(dialect) {}

TimedDecoder::Stream &TimedDecoder::streamOf(Direction direction)
{
    return direction == Direction::Received ? received_ : sent_;
}

const ronny_decoder_counters &TimedDecoder::counters(Direction direction) const
{
    return (direction == Direction::Received ? received_ : sent_).decoder.counters();
}

void TimedDecoder::feed(const Record &record, std::vector<TimedEvent> &out)
{
    if (record.followsDamage) {
        // Either stream may have lost bytes in the gap.
        for (Direction direction : {Direction::Received, Direction::Sent}) {
            scratch_.clear();
            streamOf(direction).decoder.finish(scratch_);
            stampEvents(direction, scratch_, out);
        }
    }
    Stream &stream = streamOf(record.direction);
    stream.times[stream.end] = record.timeUs;
    stream.end += record.bytes.size();
    scratch_.clear();
    stream.decoder.feed(record.bytes.data(), record.bytes.size(), scratch_);
    stampEvents(record.direction, scratch_, out);
    forgetOldRecords(stream);
}

void TimedDecoder::finish(std::vector<TimedEvent> &out)
{
    for (Direction direction : {Direction::Received, Direction::Sent}) {
        scratch_.clear();
        streamOf(direction).decoder.finish(scratch_);
        stampEvents(direction, scratch_, out);
    }
}

void TimedDecoder::stampEvents(Direction direction, std::vector<Event> &events,
                        std::vector<TimedEvent> &out)
{
    const Stream &stream = streamOf(direction);
    for (Event &event : events)
        out.push_back(TimedEvent{direction, timeAt(stream, event.offset), std::move(event)});
}

uint64_t TimedDecoder::timeAt(const Stream &stream, uint64_t offset) const
{
    // The record starting at or before the offset holds it.
    auto after = stream.times.upper_bound(offset);
    if (after == stream.times.begin())
        return 0;
    return std::prev(after)->second;
}

void TimedDecoder::forgetOldRecords(Stream &stream)
{
    // A frame still open (or re-scanned after an invalid payload) starts at
    // most one frame length before the end, so older records are no longer
    // needed; keep a generous margin.
    const uint64_t keepFrom = stream.end > 2 * RONNY_MAX_FRAME ? stream.end - 2 * RONNY_MAX_FRAME : 0;
    auto firstNeeded = stream.times.upper_bound(keepFrom);
    if (firstNeeded != stream.times.begin())
        stream.times.erase(stream.times.begin(), std::prev(firstNeeded));
}

} // namespace ronny::recording
