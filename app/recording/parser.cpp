#include "recording/parser.hpp"

#include <algorithm>
#include <cstring>

#include "recording/byte_order.hpp"
#include "recording/crc32.hpp"
#include "recording/format.hpp"
#include "recording/record_encoding.hpp"

namespace ronny::recording {

void RecordingParser::feed(const uint8_t *data, std::size_t length)
{
    if (finished_ || length == 0)
        return;
    fed_ += length;
    if (failed_) {
        // The failure report covers the whole rest of the file.
        damage_.back().length = fed_ - damage_.back().offset;
        return;
    }
    buffer_.insert(buffer_.end(), data, data + length);
    crc_.append(data, length);
    parse(false);
}

void RecordingParser::finish()
{
    if (finished_)
        return;
    if (!failed_)
        parse(true);
    finished_ = true;
}

std::vector<Record> RecordingParser::takeRecords()
{
    std::vector<Record> taken;
    taken.swap(records_);
    return taken;
}

uint64_t RecordingParser::bytesPending() const
{
    if (failed_)
        return 0;
    return damageStart_ ? fed_ - *damageStart_ : buffer_.size() - pos_;
}

void RecordingParser::parse(bool atEnd)
{
    if (!header_)
        parseHeader(atEnd);
    if (header_ && !failed_)
        parseRecords(atEnd);
    discardParsedBytes();
}

void RecordingParser::parseHeader(bool atEnd)
{
    const std::size_t have = buffer_.size();
    if (have == 0)
        return atEnd ? fail(0, "file is empty") : void();
    // A file still being written decides nothing before its magic is whole:
    // one byte of it may differ (format::kMagicBytesMayDiffer), so its first
    // byte alone cannot tell a damaged recording from something else.
    if (have < format::kMagicSize && !atEnd)
        return;
    const HeaderScan first = scanHeaderBlock(buffer_.data(), have);
    if (first.status == HeaderScan::Status::NeedMore && !atEnd)
        return;
    if (first.status == HeaderScan::Status::Complete) {
        const bool copied = first.header->formatVersion >= format::kVersionWithHeaderCopy;
        // The copy is skipped unread: the first block is intact.
        const std::size_t end = copied ? 2 * first.size : first.size;
        if (have < end && !atEnd)
            return;
        header_ = first.header;
        pos_ = std::min(end, have);
        if (std::memcmp(buffer_.data(), format::kMagic, format::kMagicSize) != 0)
            addDamage(0, format::kMagicSize, "a byte of the magic \"RONNYREC\" is damaged");
        noteHeaderWarning(first, 0);
        if (have < end) {
            if (have > first.size)
                addDamage(offsetOf(first.size), offsetOf(have), "file ends inside the header's copy");
        } else if (copied && (std::memcmp(buffer_.data() + first.size, format::kMagic, format::kMagicSize) != 0 ||
                            std::memcmp(buffer_.data() + format::kMagicSize, buffer_.data() + first.size + format::kMagicSize,
                                        first.size - format::kMagicSize) != 0))
            addDamage(offsetOf(first.size), offsetOf(end), "the header's copy is damaged (the header is intact)");
        return;
    }
    if (first.newerVersion || !startsWithMagic(buffer_.data(), have))
        return fail(first.reasonAt, first.reason);
    // The first block is damaged: its copy follows it, wherever the damage
    // (a wrong length, say) put the first block's end.
    for (std::size_t at = 1; at < have && at <= kMaxHeaderCopyOffset; ++at) {
        if (!startsWithMagic(buffer_.data() + at, have - at))
            continue;
        const HeaderScan copy = scanHeaderBlock(buffer_.data() + at, have - at);
        if (copy.status == HeaderScan::Status::NeedMore && !atEnd)
            return;
        if (copy.status == HeaderScan::Status::Complete &&
            copy.header->formatVersion >= format::kVersionWithHeaderCopy) {
            header_ = copy.header;
            addDamage(0, offsetOf(at), (first.status == HeaderScan::Status::Invalid ? first.reason : "file ends inside the header") +
                                           "; the header's copy is used");
            noteHeaderWarning(copy, at);
            pos_ = at + copy.size;
            return;
        }
    }
    if (!atEnd && have <= kMaxHeaderCopyOffset)
        return; // the copy may still come
    fail(first.status == HeaderScan::Status::Invalid ? first.reasonAt : 0,
         first.status == HeaderScan::Status::Invalid ? first.reason : "file ends inside the header");
}

void RecordingParser::parseRecords(bool atEnd)
{
    while (pos_ < buffer_.size() || (damageStart_ && atEnd)) {
        if (!damageStart_) {
            RecordScan scan = scanRecord(buffer_.data() + pos_, buffer_.size() - pos_);
            if (scan.status == RecordScan::Status::Complete) {
                scan.record.fileOffset = offsetOf(pos_);
                scan.record.followsDamage = afterDamage_;
                afterDamage_ = false;
                records_.push_back(std::move(scan.record));
                pos_ += scan.size;
                continue;
            }
            if (scan.status == RecordScan::Status::NeedMore && !atEnd)
                return; // the rest of the record is still to come
            damageStart_ = offsetOf(pos_);
            damageReason_ = scan.status == RecordScan::Status::Invalid
                                ? scan.reason
                                : "file ends inside a record (" + std::to_string(buffer_.size() - pos_) +
                                      " of " + std::to_string(scan.size) + " bytes)";
            ++pos_;
        }
        bool undecided = false;
        auto next = findNextRecord(atEnd, undecided);
        if (undecided)
            return; // where the damage ends depends on bytes still to come
        const std::size_t resume = next ? *next : buffer_.size();
        addDamage(*damageStart_, offsetOf(resume), std::move(damageReason_));
        damageStart_.reset();
        pos_ = resume;
    }
}

std::optional<std::size_t> RecordingParser::findNextRecord(bool atEnd, bool &undecided)
{
    for (; pos_ < buffer_.size(); ++pos_) {
        if (recordStartsAt(pos_, atEnd, undecided))
            return pos_;
        if (undecided)
            return std::nullopt;
    }
    // Before the end, the next record may begin in bytes still to come.
    undecided = !atEnd;
    return std::nullopt;
}

bool RecordingParser::recordStartsAt(std::size_t at, bool atEnd, bool &undecided) const
{
    const std::size_t available = buffer_.size() - at;
    const uint8_t *data = buffer_.data() + at;
    if (data[0] != format::kKindReceived && data[0] != format::kKindSent)
        return false;
    if (available < format::kRecordPrefixSize) {
        undecided = !atEnd;
        return false;
    }
    const auto length = static_cast<std::size_t>(getLittleEndian(data + format::kKindSize, format::kDataLengthSize));
    if (length == 0 || length > format::kMaxRecordData)
        return false;
    const std::size_t crcAt = format::kRecordPrefixSize + length;
    if (available < crcAt + format::kCrcSize) {
        undecided = !atEnd;
        return false;
    }
    return crc_.crcOf(at, at + crcAt) == getLittleEndian(data + crcAt, format::kCrcSize);
}

void RecordingParser::fail(uint64_t offset, std::string reason)
{
    failed_ = true;
    ++damageCount_;
    damage_.push_back(Damage{offset, fed_ - offset, std::move(reason)});
    buffer_.clear();
    crc_.clear();
    pos_ = 0;
}

void RecordingParser::noteHeaderWarning(const HeaderScan &scan, std::size_t blockAt)
{
    if (!scan.warning)
        return;
    // Reported like damage, of no bytes: nothing was skipped, and the records
    // after the header follow no damage.
    const bool afterDamage = afterDamage_;
    const uint64_t at = offsetOf(blockAt) + scan.warning->at;
    addDamage(at, at, scan.warning->reason);
    afterDamage_ = afterDamage;
}

void RecordingParser::addDamage(uint64_t from, uint64_t to, std::string reason)
{
    ++damageCount_;
    if (damage_.size() < kMaxDamageKept)
        damage_.push_back(Damage{from, to - from, std::move(reason)});
    afterDamage_ = true;
}

void RecordingParser::discardParsedBytes()
{
    if (pos_ == 0)
        return;
    buffer_.erase(buffer_.begin(), buffer_.begin() + static_cast<std::ptrdiff_t>(pos_));
    crc_.dropFront(pos_);
    bufferOffset_ += pos_;
    pos_ = 0;
}

} // namespace ronny::recording
