// `ronny decode`: a byte stream to JSON lines, one per message or error, in
// stream order; a summary on stderr. A recording (recognised by its magic)
// gives the same lines with its time ("t") and direction ("dir") added.
#include <cstdio>
#include <string>
#include <vector>

#include "cli/input.hpp"
#include "cli/recording_input.hpp"
#include "cli/stream_args.hpp"
#include "cli/subcommand.hpp"
#include "protocol/ronny_message.hpp"
#include "protocol/ronny_message_json.hpp"
#include "recording/sniff.hpp"
#include "recording/timed_decoder.hpp"
#include "recording/timed_event_json.hpp"

namespace ronny::cli {
namespace {

void printEvents(const std::vector<Event> &events)
{
    std::string text;
    for (const Event &event : events) {
        text += toJson(event).dump();
        text += '\n';
    }
    std::fwrite(text.data(), 1, text.size(), stdout);
}

void printSummary(const ronny_decoder_counters &counters, const char *stream = "")
{
    std::fprintf(stderr,
                 "ronny decode: %s%lu bytes, %lu messages, errors: %lu unknown_header, "
                 "%lu invalid_payload, %lu truncated\n",
                 stream, static_cast<unsigned long>(counters.bytes),
                 static_cast<unsigned long>(counters.messages),
                 static_cast<unsigned long>(counters.errors[RONNY_ERROR_UNKNOWN_HEADER]),
                 static_cast<unsigned long>(counters.errors[RONNY_ERROR_INVALID_PAYLOAD]),
                 static_cast<unsigned long>(counters.errors[RONNY_ERROR_TRUNCATED]));
}

// A recording: both directions decoded apart, each line with "t" and "dir".
int decodeRecording(Input &input, const std::vector<uint8_t> &start, ronny_dialect dialect)
{
    bool readFailed = false;
    const recording::Recording recorded =
        readRecordingStream(input.file(), start.data(), start.size(), readFailed);
    recording::TimedDecoder decoder(dialect);
    std::vector<recording::TimedEvent> events;
    for (const recording::Record &record : recorded.records)
        decoder.feed(record, events);
    decoder.finish(events);
    std::string text;
    for (const recording::TimedEvent &event : events) {
        text += recording::toJson(event).dump();
        text += '\n';
    }
    std::fwrite(text.data(), 1, text.size(), stdout);
    std::fflush(stdout);
    std::fprintf(stderr, "ronny decode: recording, %zu records\n", recorded.records.size());
    printSummary(decoder.counters(recording::Direction::Received), "rx: ");
    printSummary(decoder.counters(recording::Direction::Sent), "tx: ");
    return reportDamage("decode", input.name(), recorded, readFailed) ? 0 : 1;
}

} // namespace

int runDecode(const std::vector<std::string> &args)
{
    auto parsed = parseStreamArgs(args, "decode");
    if (!parsed)
        return 2;
    Input input(parsed->file);
    if (!input.ok()) {
        std::fprintf(stderr, "ronny decode: cannot read %s\n", input.error().c_str());
        return 1;
    }
    std::vector<uint8_t> chunk(64 * 1024);
    std::size_t got = std::fread(chunk.data(), 1, chunk.size(), input.file());
    if (recording::looksLikeRecording(chunk.data(), got)) {
        chunk.resize(got);
        return decodeRecording(input, chunk, parsed->dialect);
    }
    Decoder decoder(parsed->dialect);
    std::vector<Event> events;
    for (; got > 0; got = std::fread(chunk.data(), 1, chunk.size(), input.file())) {
        events.clear();
        decoder.feed(chunk.data(), got, events);
        printEvents(events);
    }
    const bool readFailed = std::ferror(input.file()) != 0;
    events.clear();
    decoder.finish(events);
    printEvents(events);
    std::fflush(stdout);
    printSummary(decoder.counters());
    if (readFailed) {
        std::fprintf(stderr, "ronny decode: read error in %s after %lu bytes\n",
                     input.name().c_str(), static_cast<unsigned long>(decoder.counters().bytes));
        return decoder.counters().bytes == 0 ? 1 : 0;
    }
    return 0;
}

} // namespace ronny::cli
