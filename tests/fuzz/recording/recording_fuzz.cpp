// libFuzzer target for the recording reader. Two kinds of input:
//  - raw: any bytes are parsed as a file, whole and split in two; both ways
//    must agree, and records and damage must stay inside the file;
//  - built (first byte odd): the input describes records that are encoded
//    properly and then cut short; the reader must return exactly the records
//    before the cut and report the cut record's offset. The record data
//    never holds a record kind byte: data that itself contains a complete,
//    checksummed record could be taken for one when reading resumes after
//    damage (docs/recording-format.md, "Limits").
#include <cstdint>
#include <cstdlib>
#include <vector>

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
        for (uint8_t &byte : chunk)
            byte &= 0x3F; // below both kind bytes ('R', 'T')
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
    check(read.records.size() == complete);
    for (std::size_t i = 0; i < complete; ++i)
        check(read.records[i].bytes == chunks[i]);
    const std::size_t cutStart = complete == 0 ? headerSize : ends[complete - 1];
    if (cut == cutStart) {
        check(read.damage.empty());
    } else {
        check(read.damage.size() == 1);
        check(read.damage[0].offset == cutStart);
    }
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t *data, std::size_t size)
{
    if (size > 0 && (data[0] & 1))
        fuzzBuilt(data, size);
    else
        fuzzRaw(data, size);
    return 0;
}
