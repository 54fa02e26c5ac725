// libFuzzer target for the recording reader. Three kinds of input:
//  - raw: any bytes are parsed as a file, whole and split in two; both ways
//    must agree, and records and damage must stay inside the file;
//  - built (first byte odd): the input describes records that are encoded
//    properly and then cut short; the reader must return exactly the records
//    before the cut and report the cut record's offset. With bit 1 of the
//    first byte the record data may hold the kind bytes 'R' and 'T': data
//    that itself contains a complete, checksummed record could be taken for
//    one when reading resumes after the cut (docs/recording-format.md,
//    "Limits"), so then records beyond the cut are allowed;
//  - header text (first byte 6 mod 8): the rest is a header body, stored in
//    two blocks with correct checksums, so that the mutations reach the
//    header text parser behind the CRC; a body the parser accepts must give
//    a readable file.
#include <cstdint>
#include <cstdlib>
#include <string>
#include <vector>

#include "recording/crc32.hpp"
#include "recording/format.hpp"
#include "recording/parser.hpp"
#include "recording/reader.hpp"
#include "recording/record_encoding.hpp"
#include "recording/session_header.hpp"
#include "recording/sniff.hpp"

using namespace ronny::recording;

namespace {

void check(bool condition)
{
    if (!condition)
        std::abort();
}

void checkInsideFile(const Recording &read, std::size_t size)
{
    uint64_t previousEnd = 0;
    for (const Damage &damage : read.damage) {
        check(damage.offset >= previousEnd);
        check(damage.offset + damage.length <= size);
        previousEnd = damage.offset + damage.length;
    }
    for (const Record &record : read.records) {
        check(record.fileOffset + format::kRecordOverhead + record.bytes.size() <= size);
        check(!record.bytes.empty() && record.bytes.size() <= format::kMaxRecordData);
    }
}

void fuzzRaw(const uint8_t *data, std::size_t size)
{
    const Recording whole = parseRecording(data, size);
    checkInsideFile(whole, size);
    check(whole.readable() || whole.records.empty());
    check(whole.readable() || !whole.damage.empty());

    const std::size_t split = size == 0 ? 0 : (data[size - 1] * size) / 256;
    RecordingParser parser;
    parser.feed(data, split);
    std::vector<Record> records = parser.takeRecords();
    parser.feed(data + split, size - split);
    parser.finish();
    for (Record &record : parser.takeRecords())
        records.push_back(std::move(record));
    check(records.size() == whole.records.size());
    for (std::size_t i = 0; i < records.size(); ++i) {
        check(records[i].fileOffset == whole.records[i].fileOffset);
        check(records[i].bytes == whole.records[i].bytes);
        check(records[i].followsDamage == whole.records[i].followsDamage);
    }
    check(parser.damage().size() == whole.damage.size());
    (void)looksLikeRecording(data, size);
}

void fuzzBuilt(const uint8_t *data, std::size_t size)
{
    SessionHeader header;
    header.link = "fuzz";
    std::vector<uint8_t> file = encodeHeader(header);
    const std::size_t headerSize = file.size();
    std::vector<std::size_t> ends;
    std::vector<std::vector<uint8_t>> chunks;
    // After the mode byte: [length byte][that many bytes]...
    for (std::size_t at = 1; at < size;) {
        const std::size_t length = std::min<std::size_t>(1 + data[at] % 32, size - at - 1);
        ++at;
        if (length == 0)
            break;
        std::vector<uint8_t> chunk(data + at, data + at + length);
        if (!(data[0] & 2)) {
            for (uint8_t &byte : chunk)
                byte &= 0x3F; // below both kind bytes ('R', 'T')
        }
        encodeRecord(file, (data[at] & 1) ? Direction::Sent : Direction::Received, at,
                     chunk.data(), chunk.size());
        chunks.push_back(std::move(chunk));
        ends.push_back(file.size());
        at += length;
    }
    const std::size_t cut = size < 2 ? file.size() : headerSize + (data[1] * (file.size() - headerSize)) / 255;
    const Recording read = parseRecording(file.data(), cut);
    check(read.readable());
    std::size_t complete = 0;
    while (complete < ends.size() && ends[complete] <= cut)
        ++complete;
    const bool kindBytesInData = (data[0] & 2) != 0;
    check(kindBytesInData ? read.records.size() >= complete : read.records.size() == complete);
    for (std::size_t i = 0; i < complete; ++i)
        check(read.records[i].bytes == chunks[i]);
    const std::size_t cutStart = complete == 0 ? headerSize : ends[complete - 1];
    if (cut == cutStart) {
        check(read.damage.empty());
    } else {
        check(!read.damage.empty() && (kindBytesInData || read.damage.size() == 1));
        check(read.damage[0].offset == cutStart);
    }
}

// One header block around `body`, its checksum right.
void appendHeaderBlock(std::vector<uint8_t> &file, const uint8_t *body, std::size_t length)
{
    const std::size_t start = file.size();
    file.insert(file.end(), format::kMagic, format::kMagic + format::kMagicSize);
    for (unsigned i = 0; i < format::kVersionSize; ++i)
        file.push_back(static_cast<uint8_t>(format::kVersion >> (8 * i)));
    for (unsigned i = 0; i < format::kBodyLengthSize; ++i)
        file.push_back(static_cast<uint8_t>(length >> (8 * i)));
    file.insert(file.end(), body, body + length);
    const uint32_t crc = crc32(file.data() + start + format::kMagicSize, file.size() - start - format::kMagicSize);
    for (unsigned i = 0; i < format::kCrcSize; ++i)
        file.push_back(static_cast<uint8_t>(crc >> (8 * i)));
}

void fuzzHeaderText(const uint8_t *data, std::size_t size)
{
    std::vector<uint8_t> file;
    appendHeaderBlock(file, data + 1, size - 1);
    appendHeaderBlock(file, data + 1, size - 1);
    const Recording read = parseRecording(file.data(), file.size());
    checkInsideFile(read, file.size());
    HeaderWarning warning;
    const auto parsed =
        parseHeaderBody(std::string(reinterpret_cast<const char *>(data + 1), size - 1), format::kVersion, &warning);
    // A body the parser takes: both blocks intact, nothing to report but a
    // value it left unread (a start_time that is no time), once, as damage of
    // no bytes. (A body it refuses may itself hold an intact header block,
    // which the search for the copy then uses: the "Limits" of the format.)
    if (parsed) {
        check(read.readable());
        if (warning.reason.empty()) {
            check(read.damage.empty());
        } else {
            check(read.damage.size() == 1);
            check(read.damage.front().length == 0);
            check(read.damage.front().reason == warning.reason);
        }
    } else {
        check(!read.damage.empty());
    }
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t *data, std::size_t size)
{
    if (size > 0 && (data[0] & 1))
        fuzzBuilt(data, size);
    else if (size > 0 && (data[0] & 7) == 6 && size - 1 <= format::kMaxHeaderBody)
        fuzzHeaderText(data, size);
    else
        fuzzRaw(data, size);
    return 0;
}
