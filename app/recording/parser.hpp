// Reads a recording from bytes as they come: feed it the file in pieces of
// any size (a whole file, or what a growing file gained since last time) and
// take the records out. A file cut short or damaged anywhere gives every
// intact record, plus a Damage report with the offset of each bad stretch;
// reading resumes at the next intact record after damage.
#ifndef RONNY_RECORDING_PARSER_HPP
#define RONNY_RECORDING_PARSER_HPP

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "recording/crc32.hpp"
#include "recording/format.hpp"
#include "recording/record.hpp"
#include "recording/session_header.hpp"

namespace ronny::recording {

class RecordingParser {
public:
    // The next bytes of the file (following those fed before).
    void feed(const uint8_t *data, std::size_t length);

    // The end of the file: bytes that do not form a whole record yet are
    // reported as damage. Until then they are only pending (the file may
    // still be being written).
    void finish();

    // Records completed since the last call, in file order.
    std::vector<Record> takeRecords();

    // The header, once its bytes have all arrived intact.
    const std::optional<SessionHeader> &header() const { return header_; }

    // The damaged stretches found so far, in file order: the first
    // kMaxDamageKept of them (a file can hold any number; they are counted).
    const std::vector<Damage> &damage() const { return damage_; }
    uint64_t damageCount() const { return damageCount_; }
    static constexpr std::size_t kMaxDamageKept = 100;

    // True when the file cannot be read as a recording at all (not one, a
    // newer format version, or a damaged header): no record will ever come,
    // and damage() says why.
    bool failed() const { return failed_; }

    uint64_t bytesFed() const { return fed_; }
    // Bytes fed that belong to no record and no damage report yet: the start
    // of a record still being written, or of damage whose end is unknown.
    uint64_t bytesPending() const;

private:
    // The farthest a header's copy can start: after the largest first block.
    static constexpr std::size_t kMaxHeaderCopyOffset =
        format::kHeaderPrefixSize + format::kMaxHeaderBody + format::kCrcSize;

    void parse(bool atEnd);
    void parseHeader(bool atEnd);
    void parseRecords(bool atEnd);
    // Offset in buffer_ of the next intact record at or after pos_: nothing
    // when there is none, or (before the end) when it is too early to tell;
    // pos_ is then where the search goes on when more bytes come. Each
    // offset is tried once, in constant time, so resynchronising is linear.
    std::optional<std::size_t> findNextRecord(bool atEnd, bool &undecided);
    bool recordStartsAt(std::size_t at, bool atEnd, bool &undecided) const;
    void fail(uint64_t offset, std::string reason);
    // A value of an intact header that could not be read, as a damage report.
    void noteHeaderWarning(const HeaderScan &scan, std::size_t blockAt);
    void addDamage(uint64_t from, uint64_t to, std::string reason);
    void discardParsedBytes();
    uint64_t offsetOf(std::size_t index) const { return bufferOffset_ + index; }

    std::vector<uint8_t> buffer_; // unparsed bytes of the file
    RunningCrc crc_;              // over buffer_, for the search after damage
    uint64_t bufferOffset_ = 0;   // file offset of buffer_[0]
    std::size_t pos_ = 0;         // next index of buffer_ to parse
    // A damaged stretch whose end is not found yet: where it starts, and why.
    std::optional<uint64_t> damageStart_;
    std::string damageReason_;
    uint64_t damageCount_ = 0;
    uint64_t fed_ = 0;
    std::optional<SessionHeader> header_;
    std::vector<Record> records_;
    std::vector<Damage> damage_;
    bool failed_ = false;
    bool finished_ = false;
    bool afterDamage_ = false; // the next record follows a damaged stretch
};

} // namespace ronny::recording

#endif
