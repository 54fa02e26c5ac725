#include "recording/session_summary.hpp"

#include <cerrno>
#include <cstring>
#include <vector>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include "recording/format.hpp"
#include "recording/parser.hpp"
#include "recording/record_encoding.hpp"

namespace ronny::recording {
namespace {

// Enough for the largest header (twice, as version 2 stores it).
constexpr std::size_t kHeadBytes = 2 * (format::kHeaderPrefixSize + format::kMaxHeaderBody + format::kCrcSize);
// The last whole record lies within the last two records' worth of bytes.
constexpr std::size_t kTailBytes = 2 * (format::kRecordOverhead + format::kMaxRecordData);

bool readAt(int fd, uint64_t offset, std::size_t length, std::vector<uint8_t> &out)
{
    out.resize(length);
    std::size_t done = 0;
    while (done < length) {
        const ssize_t got = ::pread(fd, out.data() + done, length - done, static_cast<off_t>(offset + done));
        if (got < 0 && errno == EINTR)
            continue;
        if (got <= 0)
            return got == 0 ? (out.resize(done), true) : false;
        done += static_cast<std::size_t>(got);
    }
    return true;
}

std::string systemReason(const char *what) { return std::string(what) + ": " + std::strerror(errno); }

// The last intact record in `tail` (bytes that end the file): its time, and
// how many bytes follow it.
void findLastRecord(const std::vector<uint8_t> &tail, SessionSummary &summary)
{
    std::optional<std::size_t> lastEnd;
    for (std::size_t at = 0; at < tail.size();) {
        const RecordScan scan = scanRecord(tail.data() + at, tail.size() - at);
        if (scan.status == RecordScan::Status::Complete) {
            summary.durationUs = scan.record.timeUs;
            lastEnd = at + scan.size;
            at += scan.size;
        } else {
            ++at;
        }
    }
    const std::size_t after = lastEnd ? tail.size() - *lastEnd : tail.size();
    if (after > 0 && summary.problem.empty())
        summary.problem = "the file ends with " + std::to_string(after) + " bytes that are no whole record";
}

} // namespace

SessionSummary readSessionSummary(const std::string &path)
{
    SessionSummary summary;
    const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
    if (fd < 0) {
        summary.problem = systemReason("cannot open the file");
        return summary;
    }
    struct stat status {};
    std::vector<uint8_t> bytes;
    if (::fstat(fd, &status) != 0 || !readAt(fd, 0, kHeadBytes, bytes)) {
        summary.problem = systemReason("cannot read the file");
        ::close(fd);
        return summary;
    }
    summary.fileSize = static_cast<uint64_t>(status.st_size);
    RecordingParser parser;
    parser.feed(bytes.data(), bytes.size());
    const bool whole = bytes.size() < kHeadBytes;
    if (whole)
        parser.finish();
    summary.header = parser.header();
    if (!parser.damage().empty())
        summary.problem = describe(parser.damage().front());
    for (const Record &record : parser.takeRecords())
        summary.durationUs = record.timeUs;
    if (summary.header && !whole) {
        const uint64_t from = summary.fileSize > kTailBytes ? summary.fileSize - kTailBytes : 0;
        if (readAt(fd, from, kTailBytes, bytes))
            findLastRecord(bytes, summary);
        else
            summary.problem = systemReason("cannot read the file");
    }
    ::close(fd);
    return summary;
}

} // namespace ronny::recording
