// `ronny encode`: JSON lines (as `ronny decode` prints them) back to bytes.
// Error lines turn back into their byte, so `decode | encode` reproduces a
// stream, except the data bytes of a truncated final frame. Each frame is
// written as its line is read; a line that cannot be encoded is reported
// (with its number) and left out, and the status is then 1.
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include "cli/help_argument.hpp"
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

enum class LineRead { Line, End, TooLong, Failed };

// The input's lines, read as they come: what a read returned is used at
// once, and before waiting for more input the output so far is handed to the
// system, so each frame goes out as soon as its line is in (a live stream
// into a robot's port), and memory stays one buffer whatever the input's size.
class LineReader {
public:
    explicit LineReader(Input &input) : input_(input), buffer_(64 * 1024) {}

    // The next line, without its '\n'. A line above kMaxLineBytes ends the
    // reading: an endless or binary input must not fill the memory.
    LineRead next(std::string &line)
    {
        line.clear();
        for (;;) {
            if (at_ == end_ && !refill())
                return failed_ ? LineRead::Failed : line.empty() ? LineRead::End : LineRead::Line;
            const auto *from = buffer_.data() + at_;
            const auto *newline = static_cast<const uint8_t *>(std::memchr(from, '\n', end_ - at_));
            const std::size_t taken = newline ? static_cast<std::size_t>(newline - from) : end_ - at_;
            if (line.size() + taken > kMaxLineBytes)
                return LineRead::TooLong;
            line.append(reinterpret_cast<const char *>(from), taken);
            at_ += taken;
            if (newline) {
                ++at_;
                return LineRead::Line;
            }
        }
    }
    int readError() const { return readError_; }

private:
    bool refill()
    {
        flushOut();
        const long got = input_.readSome(buffer_.data(), buffer_.size());
        if (got < 0) {
            failed_ = true;
            readError_ = errno;
        }
        at_ = 0;
        end_ = got > 0 ? static_cast<std::size_t>(got) : 0;
        return end_ > 0;
    }

    Input &input_;
    std::vector<uint8_t> buffer_;
    std::size_t at_ = 0;
    std::size_t end_ = 0;
    bool failed_ = false;
    int readError_ = 0;
};

bool isBlank(const std::string &line)
{
    return line.find_first_not_of(" \t\r") == std::string::npos;
}

} // namespace

int runEncode(const std::vector<std::string> &args)
{
    if (const auto status = answerHelp(args, "encode", streamUsage("encode")))
        return *status;
    auto parsed = parseStreamArgs(args, "encode");
    if (!parsed)
        return 2;
    Input input(parsed->file);
    if (!input.ok()) {
        std::fprintf(stderr, "ronny encode: cannot read %s\n", input.error().c_str());
        return 1;
    }
    LineReader lines(input);
    std::string line;
    unsigned long lineNumber = 0;
    unsigned long problems = 0;
    const auto problem = [&](const std::string &why) {
        if (++problems <= kMaxProblemsShown)
            std::fprintf(stderr, "ronny encode: %s:%lu: %s\n", input.name().c_str(), lineNumber, why.c_str());
    };
    LineRead read;
    // Nothing more can reach the output after a failed write: reading stops.
    while (!outputFailed() && (read = lines.next(line)) != LineRead::End) {
        if (read == LineRead::Failed) {
            problem(std::string("read error: ") + std::strerror(lines.readError()));
            break;
        }
        ++lineNumber;
        if (read == LineRead::TooLong) {
            problem("line longer than " + std::to_string(kMaxLineBytes) + " bytes; reading stopped");
            break;
        }
        if (isBlank(line))
            continue;
        try {
            const std::vector<uint8_t> bytes = encodeJsonLine(line, parsed->dialect);
            writeOut(reinterpret_cast<const char *>(bytes.data()), bytes.size());
        } catch (const std::invalid_argument &e) {
            problem(e.what());
        }
    }
    const bool written = finishOutput("encode");
    if (problems > kMaxProblemsShown)
        std::fprintf(stderr, "ronny encode: %s: %lu more problems not shown\n", input.name().c_str(),
                     problems - kMaxProblemsShown);
    if (problems > 0)
        std::fprintf(stderr, "ronny encode: %lu line(s) could not be encoded and were left out\n", problems);
    return written && problems == 0 ? 0 : 1;
}

} // namespace ronny::cli
