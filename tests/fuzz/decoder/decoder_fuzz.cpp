// libFuzzer target for the streaming decoder. Besides crashes and sanitizer
// findings it checks the decoder's promises on every input:
//  - the fast paths give exactly the plain path's events and counters
//    (ronny_decoder_feed_plain, the byte-at-a-time state machine), fed
//    whole, byte by byte, or in input-chosen chunks that switch between
//    ronny_decoder_feed and ronny_decoder_feed_byte;
//  - the counters agree with the events and count every byte fed;
//  - events come in stream order and account for every byte exactly once;
//  - every decoded message re-encodes to its own frame bytes;
//  - ronny_unpack of the whole input agrees with the table's frame length.
// Input layout: byte 0 chooses the dialect (bit 0) and the chunking; the
// rest is the stream.
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <vector>

#include "protocol/ronny_decoder_plain.h"
#include "protocol/ronny_protocol.h"

namespace {

struct Event {
    int kind;
    int error;
    uint8_t header;
    uint64_t offset;
    std::vector<uint8_t> frame;
    int messageId;
    std::vector<uint8_t> repacked; // the message encoded again
};

bool operator==(const Event &a, const Event &b)
{
    return a.kind == b.kind && a.error == b.error && a.header == b.header &&
           a.offset == b.offset && a.frame == b.frame && a.messageId == b.messageId &&
           a.repacked == b.repacked;
}

void require(bool holds, const char *what)
{
    if (!holds) {
        std::fprintf(stderr, "decoder invariant violated: %s\n", what);
        std::abort();
    }
}

void record(void *context, const ronny_event *event)
{
    auto *events = static_cast<std::vector<Event> *>(context);
    Event copy{event->kind, event->kind == RONNY_EVENT_ERROR ? event->error : 0, event->header,
               event->offset, std::vector<uint8_t>(event->frame, event->frame + event->length),
               -1, {}};
    if (event->kind == RONNY_EVENT_MESSAGE) {
        copy.messageId = event->message.id;
        uint8_t buffer[RONNY_MAX_FRAME];
        const size_t length = ronny_pack(&event->message, buffer, sizeof buffer);
        copy.repacked.assign(buffer, buffer + length);
    }
    events->push_back(copy);
}

struct Run {
    std::vector<Event> events;
    ronny_decoder_counters counters;
};

enum class Feed { Fast, Plain };

// chunkSeed 0 = whole; otherwise chunks of 1 + (seed * i) % 7 bytes, every
// third chunk (fast path only) fed byte by byte.
Run decode(ronny_dialect dialect, const uint8_t *data, size_t size, unsigned chunkSeed, Feed feed)
{
    Run run;
    ronny_decoder decoder;
    ronny_decoder_init(&decoder, dialect);
    auto feedChunk = [&](const uint8_t *chunk, size_t length, bool byteByByte) {
        if (feed == Feed::Plain)
            ronny_decoder_feed_plain(&decoder, chunk, length, record, &run.events);
        else if (byteByByte)
            for (size_t i = 0; i < length; ++i)
                ronny_decoder_feed_byte(&decoder, chunk[i], record, &run.events);
        else
            ronny_decoder_feed(&decoder, chunk, length, record, &run.events);
    };
    if (chunkSeed == 0) {
        feedChunk(data, size, false);
    } else {
        for (size_t at = 0, i = 0; at < size; ++i) {
            size_t chunk = 1 + (chunkSeed * i) % 7;
            if (chunk > size - at)
                chunk = size - at;
            feedChunk(data + at, chunk, i % 3 == 2);
            at += chunk;
        }
    }
    ronny_decoder_finish(&decoder, record, &run.events);
    run.counters = decoder.counters;
    return run;
}

Run decodeByteByByte(ronny_dialect dialect, const uint8_t *data, size_t size)
{
    Run run;
    ronny_decoder decoder;
    ronny_decoder_init(&decoder, dialect);
    for (size_t i = 0; i < size; ++i)
        ronny_decoder_feed_byte(&decoder, data[i], record, &run.events);
    ronny_decoder_finish(&decoder, record, &run.events);
    run.counters = decoder.counters;
    return run;
}

bool sameCounters(const ronny_decoder_counters &a, const ronny_decoder_counters &b)
{
    return std::memcmp(&a, &b, sizeof a) == 0;
}

void checkCountersAndCoverage(const Run &run, size_t size)
{
    uint64_t messages = 0;
    uint64_t errors[RONNY_ERROR_KIND_COUNT] = {};
    size_t accounted = 0;
    for (size_t i = 0; i < run.events.size(); ++i) {
        const Event &event = run.events[i];
        require(event.offset < size, "event offset inside the stream");
        require(!event.frame.empty() && event.frame[0] == event.header, "frame starts with header");
        if (i > 0)
            require(event.offset > run.events[i - 1].offset, "events in stream order");
        if (event.kind == RONNY_EVENT_MESSAGE) {
            ++messages;
            accounted += event.frame.size();
            require(event.repacked == event.frame, "message re-encodes to its frame");
        } else {
            require(event.error >= 0 && event.error < RONNY_ERROR_KIND_COUNT, "error kind");
            ++errors[event.error];
            // Unknown and invalid headers consume one byte (the rest of an
            // invalid frame is scanned again); a truncated frame all it got.
            accounted += event.error == RONNY_ERROR_TRUNCATED ? event.frame.size() : 1;
        }
    }
    require(run.counters.messages == messages, "message counter");
    for (int kind = 0; kind < RONNY_ERROR_KIND_COUNT; ++kind)
        require(run.counters.errors[kind] == errors[kind], "error counters");
    require(run.counters.bytes == size, "byte counter");
    require(accounted == size, "every byte accounted for once");
}

void checkUnpack(ronny_dialect dialect, const uint8_t *data, size_t size)
{
    ronny_message message;
    std::memset(&message, 0, sizeof message);
    if (ronny_unpack(dialect, data, size, &message) != 1)
        return;
    require(size == ronny_frame_length(dialect, data[0]), "unpack accepts only a whole frame");
    uint8_t buffer[RONNY_MAX_FRAME];
    require(ronny_pack(&message, buffer, sizeof buffer) == size &&
                std::memcmp(buffer, data, size) == 0,
            "unpacked frame packs to the same bytes");
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t *input, size_t inputSize)
{
    if (inputSize == 0)
        return 0;
    const ronny_dialect dialect = (input[0] & 1u) ? RONNY_DIALECT_2015 : RONNY_DIALECT_STANDARD;
    const unsigned chunkSeed = 1u + (input[0] >> 1);
    const uint8_t *stream = input + 1;
    const size_t size = inputSize - 1;

    const Run plain = decode(dialect, stream, size, 0, Feed::Plain);
    checkCountersAndCoverage(plain, size);
    const Run whole = decode(dialect, stream, size, 0, Feed::Fast);
    require(whole.events == plain.events && sameCounters(whole.counters, plain.counters),
            "the fast path fed whole gives the plain path's events and counters");
    const Run chunked = decode(dialect, stream, size, chunkSeed, Feed::Fast);
    require(chunked.events == plain.events && sameCounters(chunked.counters, plain.counters),
            "the fast paths fed in chunks give the plain path's events and counters");
    const Run byteByByte = decodeByteByByte(dialect, stream, size);
    require(byteByByte.events == plain.events && sameCounters(byteByByte.counters, plain.counters),
            "feeding byte by byte gives the plain path's events and counters");
    require(decode(dialect, stream, size, chunkSeed, Feed::Plain).events == plain.events,
            "the plain path fed in chunks gives the same events");
    checkUnpack(dialect, stream, size);
    return 0;
}
