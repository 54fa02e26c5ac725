#include "tests/support/timed_events.hpp"

#include "session/command_frames.hpp"

namespace ronny::test {

std::vector<recording::TimedEvent> received(std::vector<ronny::Event> events, uint64_t timeUs)
{
    std::vector<recording::TimedEvent> timed;
    for (ronny::Event &event : events) {
        timed.push_back({recording::Direction::Received, timeUs, std::move(event)});
    }
    return timed;
}

void appendEvents(const link::DecodedBatch &batch, recording::Direction direction, std::vector<ronny::Event> &out)
{
    for (const recording::TimedEvent &event : batch.events) {
        if (event.direction == direction) {
            out.push_back(event.event);
        }
    }
}

std::vector<ronny::Event> decodedEvents(const QByteArray &bytes, ronny_dialect dialect)
{
    ronny::Decoder decoder(dialect);
    std::vector<ronny::Event> events;
    decoder.feed(reinterpret_cast<const uint8_t *>(bytes.constData()), static_cast<std::size_t>(bytes.size()), events);
    return events;
}

int openingRequestRows() { return static_cast<int>(decodedEvents(session::robotStateRequestFrames()).size()); }

} // namespace ronny::test
