// libFuzzer target for the timed decoder (what `ronny decode` and `ronny
// export` run over a recording's records): records of any direction, time
// and bytes, some after damage, never crash it; events come in order of their
// stream offsets and every received byte is counted.
#include <cstdint>
#include <cstdlib>
#include <vector>

#include "recording/timed_decoder.hpp"

using namespace ronny::recording;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t *data, std::size_t size)
{
    TimedDecoder decoder(size > 0 && (data[0] & 1) ? RONNY_DIALECT_2015 : RONNY_DIALECT_STANDARD);
    std::vector<TimedEvent> events;
    uint64_t received = 0;
    // [flags][time byte][length][bytes]...: flags bit 0 direction, bit 1 after damage.
    for (std::size_t at = 1; at + 3 <= size;) {
        Record record;
        record.direction = (data[at] & 1) ? Direction::Sent : Direction::Received;
        record.followsDamage = (data[at] & 2) != 0;
        record.timeUs = static_cast<uint64_t>(data[at + 1]) << (data[at] >> 2);
        const std::size_t length = std::min<std::size_t>(1 + data[at + 2], size - at - 3);
        at += 3;
        if (length == 0)
            break;
        record.bytes.assign(data + at, data + at + length);
        at += length;
        if (record.direction == Direction::Received)
            received += record.bytes.size();
        decoder.feed(record, events);
    }
    decoder.finish(events);
    if (decoder.counters(Direction::Received).bytes != received)
        std::abort();
    uint64_t lastOffset[2] = {0, 0};
    for (const TimedEvent &event : events) {
        uint64_t &last = lastOffset[event.direction == Direction::Sent];
        if (event.event.offset < last)
            std::abort();
        last = event.event.offset;
    }
    return 0;
}
