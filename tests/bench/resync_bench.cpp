// Resynchronisation after damage: the reader's time for files whose damaged
// stretch is the worst case (every offset looks like the start of a record:
// kind 'R' and a data length of 4096, "R\x00\x10" repeated), fed in 64 KB
// pieces as the commands and the station read, and whole. Prints figures;
// asserts nothing. (Before the running CRC, 786 KB took 21.6 s.)
#include <chrono>
#include <cstdio>
#include <cstring>
#include <vector>

#include "recording/parser.hpp"
#include "recording/record_encoding.hpp"
#include "recording/session_header.hpp"

using namespace ronny::recording;

namespace {

std::vector<uint8_t> worstCase(std::size_t garbage)
{
    std::vector<uint8_t> bytes = encodeHeader(SessionHeader{});
    static const uint8_t pattern[] = {'R', 0x00, 0x10};
    for (std::size_t i = 0; i < garbage; ++i)
        bytes.push_back(pattern[i % sizeof pattern]);
    const uint8_t data[] = {0x30, 0x01, 0x02};
    encodeRecord(bytes, Direction::Received, 1000, data, sizeof data);
    return bytes;
}

double secondsToParse(const std::vector<uint8_t> &bytes, std::size_t piece, std::size_t &records)
{
    const auto start = std::chrono::steady_clock::now();
    RecordingParser parser;
    records = 0;
    for (std::size_t at = 0; at < bytes.size(); at += piece) {
        parser.feed(bytes.data() + at, std::min(piece, bytes.size() - at));
        records += parser.takeRecords().size();
    }
    parser.finish();
    records += parser.takeRecords().size();
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

} // namespace

int main(int argc, char **argv)
{
    const bool quick = argc > 1 && std::strcmp(argv[1], "--quick") == 0;
    std::vector<std::size_t> sizes = {196u << 10, 786u << 10, 1u << 20};
    if (!quick)
        sizes.push_back(16u << 20);
    std::printf("%-12s %-10s %-10s %s\n", "damage", "64 KB", "whole", "records after it");
    for (std::size_t size : sizes) {
        const std::vector<uint8_t> bytes = worstCase(size);
        std::size_t records = 0;
        const double pieces = secondsToParse(bytes, 64 * 1024, records);
        const double whole = secondsToParse(bytes, bytes.size(), records);
        std::printf("%-12zu %-10.3f %-10.3f %zu\n", size, pieces, whole, records);
    }
    return 0;
}
