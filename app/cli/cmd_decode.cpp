// `ronny decode`: a byte stream to JSON lines, one per message or error, in
// stream order; a summary on stderr.
#include <cstdio>
#include <string>
#include <vector>

#include "command.hpp"
#include "input.hpp"
#include "ronny_message.hpp"
#include "stream_args.hpp"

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

void printSummary(const ronny_decoder_counters &counters)
{
    std::fprintf(stderr,
                 "ronny decode: %lu bytes, %lu messages, errors: %lu unknown_header, "
                 "%lu invalid_payload, %lu truncated\n",
                 static_cast<unsigned long>(counters.bytes),
                 static_cast<unsigned long>(counters.messages),
                 static_cast<unsigned long>(counters.errors[RONNY_ERROR_UNKNOWN_HEADER]),
                 static_cast<unsigned long>(counters.errors[RONNY_ERROR_INVALID_PAYLOAD]),
                 static_cast<unsigned long>(counters.errors[RONNY_ERROR_TRUNCATED]));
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
    Decoder decoder(parsed->dialect);
    std::vector<uint8_t> chunk(64 * 1024);
    std::vector<Event> events;
    std::size_t got;
    while ((got = std::fread(chunk.data(), 1, chunk.size(), input.file())) > 0) {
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
