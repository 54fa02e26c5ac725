// libFuzzer target for `ronny encode`'s line encoder: any line of text must
// give bytes or a std::invalid_argument (the command prints it with the line
// number), never another exception or a crash. An encoded message must
// decode back to one event of the same bytes.
#include <cstdint>
#include <cstdlib>
#include <stdexcept>
#include <string>

#include "cli/json_line.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t *data, std::size_t size)
{
    const std::string line(reinterpret_cast<const char *>(data), size);
    for (ronny_dialect dialect : {RONNY_DIALECT_STANDARD, RONNY_DIALECT_2015}) {
        std::vector<uint8_t> bytes;
        try {
            bytes = ronny::cli::encodeJsonLine(line, dialect);
        } catch (const std::invalid_argument &) {
            continue;
        }
        if (bytes.empty())
            std::abort();
        ronny::Decoder decoder(dialect);
        std::vector<ronny::Event> events = decoder.feed(bytes);
        decoder.finish(events);
        if (events.size() != 1 || (!events[0].isError && events[0].frame != bytes))
            std::abort();
    }
    return 0;
}
