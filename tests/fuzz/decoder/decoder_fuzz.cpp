// libFuzzer target for the streaming decoder. Besides crashes and sanitizer
// findings it checks the decoder's promises on every input:
//  - feeding the stream whole, byte by byte, or in input-chosen chunks gives
//    identical events;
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

#include "protocol/ronny_protocol.h"

namespace {

struct Event {
    int kind;
    int error;
    uint8_t header;
    uint32_t offset;
    std::vector<uint8_t> frame;
    int messageId;
    std::vector<uint8_t> repacked; // the message encoded again
};

bool operator==(const Event &a, const Event &b)
{
    return a.kind == b.kind && a.error == b.error && a.header == b.header &&
           a.offset == b.offset && a.frame == b.frame && a.messageId == b.messageId;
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

// chunkSeed 0 = whole; otherwise chunks of 1 + (seed * i) % 7 bytes.
Run decode(ronny_dialect dialect, const uint8_t *data, size_t size, unsigned chunkSeed)
{
    Run run;
    ronny_decoder decoder;
    ronny_decoder_init(&decoder, dialect);
    if (chunkSeed == 0) {
        ronny_decoder_feed(&decoder, data, size, record, &run.events);
    } else {
        for (size_t at = 0, i = 0; at < size; ++i) {
            size_t chunk = 1 + (chunkSeed * i) % 7;
            if (chunk > size - at)
                chunk = size - at;
            ronny_decoder_feed(&decoder, data + at, chunk, record, &run.events);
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

void checkCountersAndCoverage(const Run &run, size_t size)
{
    uint32_t messages = 0;
    uint32_t errors[RONNY_ERROR_KIND_COUNT] = {};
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

    const Run whole = decode(dialect, stream, size, 0);
    checkCountersAndCoverage(whole, size);
    require(decode(dialect, stream, size, chunkSeed).events == whole.events,
            "chunked feeding gives the same events");
    require(decodeByteByByte(dialect, stream, size).events == whole.events,
            "byte-by-byte feeding gives the same events");
    checkUnpack(dialect, stream, size);
    return 0;
}
