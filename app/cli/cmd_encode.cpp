// `ronny encode`: JSON lines (as `ronny decode` prints them) back to bytes.
// Error lines turn back into their byte, so `decode | encode` reproduces a
// stream, except the data bytes of a truncated final frame.
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <iostream>
#include <string>
#include <vector>

#include "cli/input.hpp"
#include "cli/json_line.hpp"
#include "cli/output.hpp"
#include "cli/stream_args.hpp"
#include "cli/subcommand.hpp"

namespace ronny::cli {
namespace {

// A line of `ronny decode` is under 300 bytes; a longer one is not a message.
constexpr std::size_t kMaxLineBytes = 4096;
// Problems listed; the rest are only counted.
constexpr unsigned long kMaxProblemsShown = 20;

enum class LineRead { Line, End, TooLong };

// The next line, without its '\n'. A line above kMaxLineBytes ends the
// reading: an endless or binary input must not fill the memory.
LineRead readLine(std::FILE *file, std::string &line)
{
    line.clear();
    int c;
    while ((c = std::fgetc(file)) != EOF) {
        if (c == '\n')
            return LineRead::Line;
        if (line.size() == kMaxLineBytes)
            return LineRead::TooLong;
        line += static_cast<char>(c);
    }
    return line.empty() ? LineRead::End : LineRead::Line;
}

bool isBlank(const std::string &line)
{
    return line.find_first_not_of(" \t\r") == std::string::npos;
}

} // namespace

int runEncode(const std::vector<std::string> &args)
{
    auto parsed = parseStreamArgs(args, "encode");
    if (!parsed)
        return 2;
    Input input(parsed->file);
    if (!input.ok()) {
        std::fprintf(stderr, "ronny encode: cannot read %s\n", input.error().c_str());
        return 1;
    }
    std::vector<uint8_t> out;
    std::string line;
    unsigned long lineNumber = 0;
    unsigned long problems = 0;
    const auto problem = [&](const std::string &why) {
        if (++problems <= kMaxProblemsShown)
            std::fprintf(stderr, "ronny encode: %s:%lu: %s\n", input.name().c_str(), lineNumber, why.c_str());
    };
    LineRead read;
    while ((read = readLine(input.file(), line)) != LineRead::End) {
        ++lineNumber;
        if (read == LineRead::TooLong) {
            problem("line longer than " + std::to_string(kMaxLineBytes) + " bytes; reading stopped");
            break;
        }
        if (isBlank(line))
            continue;
        try {
            const std::vector<uint8_t> bytes = encodeJsonLine(line, parsed->dialect);
            out.insert(out.end(), bytes.begin(), bytes.end());
        } catch (const std::invalid_argument &e) {
            problem(e.what());
        }
    }
    if (std::ferror(input.file()))
        problem(std::string("read error: ") + std::strerror(errno));
    if (problems > kMaxProblemsShown)
        std::fprintf(stderr, "ronny encode: %s: %lu more problems not shown\n", input.name().c_str(),
                     problems - kMaxProblemsShown);
    if (problems > 0) {
        std::fprintf(stderr, "ronny encode: %lu line(s) could not be encoded; nothing written\n",
                     problems);
        return 1;
    }
    writeOut(reinterpret_cast<const char *>(out.data()), out.size());
    return finishOutput("encode") ? 0 : 1;
}

} // namespace ronny::cli
