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
    const std::size_t magicBytes = std::min(have, format::kMagicSize);
    if (std::memcmp(buffer_.data(), format::kMagic, magicBytes) != 0)
        return fail(0, "not a Ronny recording (the file does not start with \"RONNYREC\")");
    const char *cutShort = "file ends inside the header";
    if (have < format::kHeaderPrefixSize)
        return atEnd ? fail(0, cutShort) : void();

    const uint8_t *prefix = buffer_.data();
    const auto version =
        static_cast<uint16_t>(getLittleEndian(prefix + format::kMagicSize, format::kVersionSize));
    if (version != format::kVersion)
        return fail(format::kMagicSize, "format version " + std::to_string(version) +
                                            " is not supported (this program reads version " +
                                            std::to_string(format::kVersion) + ")");
    const std::size_t bodyAt = format::kHeaderPrefixSize;
    const auto bodyLength = static_cast<std::size_t>(
        getLittleEndian(prefix + format::kMagicSize + format::kVersionSize, format::kBodyLengthSize));
    if (bodyLength > format::kMaxHeaderBody)
        return fail(format::kMagicSize + format::kVersionSize,
                    "header length " + std::to_string(bodyLength) + " above the limit " +
                        std::to_string(format::kMaxHeaderBody));
    const std::size_t crcAt = bodyAt + bodyLength;
    if (have < crcAt + format::kCrcSize)
        return atEnd ? fail(0, cutShort) : void();
    const uint32_t crc = crc32(prefix + format::kMagicSize, crcAt - format::kMagicSize);
    if (crc != getLittleEndian(prefix + crcAt, format::kCrcSize))
        return fail(0, "header checksum mismatch");

    auto header = parseHeaderBody(
        std::string(reinterpret_cast<const char *>(prefix + bodyAt), bodyLength), version);
    if (!header)
        return fail(bodyAt, "header text is malformed");
    header_ = std::move(header);
    pos_ = crcAt + format::kCrcSize;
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
