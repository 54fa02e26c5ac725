// libFuzzer target for the two readers of session files on disk that the
// recording target (which parses bytes in memory) does not reach:
//  - recording::FileReader, following a file that grows: the input is
//    written to a file in pieces (their sizes taken from the input), polled
//    after each piece, then finished. It must find exactly the records, the
//    header and the damage that reading the whole file at once finds;
//  - recording::readSessionSummary (the session list's reader of a file's
//    header and its end): it must never throw, give the file's size, and
//    agree with the whole file's header. An intact file's summary has the
//    last record's time and no problem.
// With bit 0 of the first byte set, the input's intact records are appended
// again (with later times) until the file is longer than the summary's head
// (two header blocks of the largest size, about 128 KB), so its tail path
// is taken too; the size limit (-max_len) reaches past the header limit.
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include <fcntl.h>
#include <unistd.h>

#include "recording/format.hpp"
#include "recording/reader.hpp"
#include "recording/record_encoding.hpp"
#include "recording/session_summary.hpp"

using namespace ronny::recording;

namespace {

void check(bool condition)
{
    if (!condition)
        std::abort();
}

// Longer than the summary reads from the start (session_summary.cpp).
constexpr std::size_t kLongFile = 2 * (format::kHeaderPrefixSize + format::kMaxHeaderBody + format::kCrcSize) + 4096;

const std::string &scratchPath()
{
    static const std::string path =
        (std::filesystem::temp_directory_path() / ("ronny-session-files-fuzz-" + std::to_string(::getpid()) + ".ronnyrec"))
            .string();
    return path;
}

// The scratch file emptied, open for writing (-1 when it cannot be made).
int openEmpty()
{
    return ::open(scratchPath().c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0600);
}

void writeAll(int fd, const uint8_t *data, std::size_t length)
{
    while (length > 0) {
        const ssize_t written = ::write(fd, data, length);
        check(written > 0);
        data += written;
        length -= static_cast<std::size_t>(written);
    }
}

// The input, and when asked its intact records again until the file is long.
std::vector<uint8_t> fileBytes(const uint8_t *data, std::size_t size)
{
    std::vector<uint8_t> bytes(data + 1, data + size);
    if ((data[0] & 1) == 0)
        return bytes;
    const Recording read = parseRecording(bytes.data(), bytes.size());
    if (read.records.empty())
        return bytes;
    uint64_t timeUs = read.durationUs();
    for (std::size_t i = 0; bytes.size() < kLongFile; i = (i + 1) % read.records.size()) {
        const Record &record = read.records[i];
        encodeRecord(bytes, record.direction, ++timeUs, record.bytes.data(), record.bytes.size());
    }
    return bytes;
}

bool sameRecords(const std::vector<Record> &a, const std::vector<Record> &b)
{
    if (a.size() != b.size())
        return false;
    for (std::size_t i = 0; i < a.size(); ++i) {
        if (a[i].direction != b[i].direction || a[i].timeUs != b[i].timeUs || a[i].bytes != b[i].bytes ||
            a[i].fileOffset != b[i].fileOffset || a[i].followsDamage != b[i].followsDamage)
            return false;
    }
    return true;
}

bool sameDamage(const std::vector<Damage> &a, const std::vector<Damage> &b)
{
    if (a.size() != b.size())
        return false;
    for (std::size_t i = 0; i < a.size(); ++i) {
        if (a[i].offset != b[i].offset || a[i].length != b[i].length || a[i].reason != b[i].reason)
            return false;
    }
    return true;
}

bool sameHeader(const std::optional<SessionHeader> &a, const std::optional<SessionHeader> &b)
{
    if (!a || !b)
        return !a && !b;
    return a->formatVersion == b->formatVersion && a->appVersion == b->appVersion &&
           a->startUnixUs == b->startUnixUs && a->link == b->link && a->linkSettings == b->linkSettings;
}

// The file written piece by piece, polled after each: pieces of 1 to 256
// bytes, their sizes the file's own bytes in turn.
void fuzzGrowingFile(const std::vector<uint8_t> &bytes, const Recording &whole)
{
    const int fd = openEmpty();
    check(fd >= 0);
    FileReader reader(scratchPath());
    std::vector<Record> found = reader.poll();
    for (std::size_t at = 0, turn = 0; at < bytes.size(); ++turn) {
        const std::size_t piece = std::min<std::size_t>(bytes.size() - at, 1 + bytes[turn % bytes.size()]);
        writeAll(fd, bytes.data() + at, piece);
        at += piece;
        for (Record &record : reader.poll())
            found.push_back(std::move(record));
    }
    ::close(fd);
    for (Record &record : reader.finish())
        found.push_back(std::move(record));
    check(sameHeader(reader.header(), whole.header));
    check(sameRecords(found, whole.records));
    check(sameDamage(reader.damage(), whole.damage));
}

void fuzzSummary(const std::vector<uint8_t> &bytes, const Recording &whole)
{
    const int fd = openEmpty();
    check(fd >= 0);
    writeAll(fd, bytes.data(), bytes.size());
    ::close(fd);
    const SessionSummary summary = readSessionSummary(scratchPath());
    check(summary.fileSize == bytes.size());
    check(sameHeader(summary.header, whole.header));
    check(summary.header || !summary.problem.empty());
    if (whole.readable() && whole.damage.empty() && !whole.records.empty() && bytes.size() < kLongFile) {
        check(summary.durationUs == whole.records.back().timeUs);
        check(summary.problem.empty());
    }
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t *data, std::size_t size)
{
    if (size < 1)
        return 0;
    const std::vector<uint8_t> bytes = fileBytes(data, size);
    const Recording whole = parseRecording(bytes.data(), bytes.size());
    // The growing reader reads small pieces: a long file is only summarised.
    if (bytes.size() <= 16 * 1024)
        fuzzGrowingFile(bytes, whole);
    fuzzSummary(bytes, whole);
    return 0;
}
