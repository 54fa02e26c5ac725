// `ronny decode`: a byte stream to JSON lines, one per message or error, in
// stream order; a summary on stderr. A recording (recognised by its magic)
// gives the same lines with its time ("t") and direction ("dir") added.
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include "cli/help_argument.hpp"
#include "cli/input.hpp"
#include "cli/output.hpp"
#include "cli/recording_input.hpp"
#include "cli/stream_args.hpp"
#include "cli/subcommand.hpp"
#include "protocol/ronny_message.hpp"
#include "protocol/ronny_message_json.hpp"
#include "recording/format.hpp"
#include "recording/sniff.hpp"
#include "recording/timed_decoder.hpp"
#include "recording/timed_event_json.hpp"

namespace ronny::cli {
namespace {

// One line per event; none more once a write has failed (a chunk of garbage
// is thousands of lines, and nothing of them could be shown).
template <typename Events>
void printEvents(const Events &events)
{
    for (const auto &event : events) {
        if (outputFailed())
            return;
        writeOut(toJson(event).dump() + '\n');
    }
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

// A recording: both directions decoded apart, each line with "t" and "dir",
// printed record by record as the file is read. Reading stops at the first
// failed write (a full disk, a closed pipe): the rest could not be shown.
int decodeRecording(Input &input, const std::vector<uint8_t> &start, ronny_dialect dialect)
{
    RecordingStream stream(input, start.data(), start.size());
    recording::TimedDecoder decoder(dialect);
    std::vector<recording::TimedEvent> events;
    recording::Record record;
    while (!outputFailed() && stream.next(record)) {
        decoder.feed(record, events);
        printEvents(events);
        events.clear();
    }
    decoder.finish(events);
    printEvents(events);
    const bool written = finishOutput("decode");
    std::fprintf(stderr, "ronny decode: recording, %zu records\n", stream.recordsRead());
    printSummary(decoder.counters(recording::Direction::Received), "rx: ");
    printSummary(decoder.counters(recording::Direction::Sent), "tx: ");
    return reportDamage("decode", input.name(), stream) && written ? 0 : 1;
}

} // namespace

int runDecode(const std::vector<std::string> &args)
{
    if (const auto status = answerHelp(args, "decode", streamUsage("decode")))
        return *status;
    auto parsed = parseStreamArgs(args, "decode");
    if (!parsed)
        return 2;
    Input input(parsed->file);
    if (!input.ok()) {
        std::fprintf(stderr, "ronny decode: cannot read %s\n", input.error().c_str());
        return 1;
    }
    std::vector<uint8_t> chunk(64 * 1024);
    // The magic's bytes may come in pieces from a pipe.
    long got = 0;
    std::size_t start = 0;
    while (start < recording::format::kMagicSize && (got = input.readSome(chunk.data() + start, chunk.size() - start)) > 0)
        start += static_cast<std::size_t>(got);
    if (recording::looksLikeRecording(chunk.data(), start)) {
        chunk.resize(start);
        return decodeRecording(input, chunk, parsed->dialect);
    }
    Decoder decoder(parsed->dialect);
    std::vector<Event> events;
    for (std::size_t length = start; length > 0 && !outputFailed();) {
        events.clear();
        decoder.feed(chunk.data(), length, events);
        printEvents(events);
        flushOut();
        got = input.readSome(chunk.data(), chunk.size());
        length = got > 0 ? static_cast<std::size_t>(got) : 0;
    }
    const bool readFailed = got < 0;
    const int readError = errno;
    events.clear();
    decoder.finish(events);
    printEvents(events);
    const bool written = finishOutput("decode");
    printSummary(decoder.counters());
    if (readFailed) {
        std::fprintf(stderr, "ronny decode: read error in %s after %lu bytes: %s\n", input.name().c_str(),
                     static_cast<unsigned long>(decoder.counters().bytes), std::strerror(readError));
        return decoder.counters().bytes == 0 || !written ? 1 : 0;
    }
    return written ? 0 : 1;
}

} // namespace ronny::cli
