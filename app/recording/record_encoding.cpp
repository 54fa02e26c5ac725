#include "recording/record_encoding.hpp"

#include <cstdio>

#include "recording/byte_order.hpp"
#include "recording/crc32.hpp"
#include "recording/format.hpp"

namespace ronny::recording {
namespace {

RecordScan invalid(std::string reason)
{
    RecordScan scan;
    scan.status = RecordScan::Status::Invalid;
    scan.reason = std::move(reason);
    return scan;
}

RecordScan needMore(std::size_t size)
{
    RecordScan scan;
    scan.status = RecordScan::Status::NeedMore;
    scan.size = size;
    return scan;
}

bool directionOfKind(uint8_t kind, Direction &direction)
{
    if (kind == format::kKindReceived)
        direction = Direction::Received;
    else if (kind == format::kKindSent)
        direction = Direction::Sent;
    else
        return false;
    return true;
}

std::string hex(uint8_t byte)
{
    char text[8];
    std::snprintf(text, sizeof text, "0x%02x", byte);
    return text;
}

} // namespace

void encodeRecord(std::vector<uint8_t> &out, Direction direction, uint64_t timeUs,
                  const uint8_t *data, std::size_t length)
{
    const std::size_t start = out.size();
    out.push_back(direction == Direction::Received ? format::kKindReceived : format::kKindSent);
    putLittleEndian(out, length, format::kDataLengthSize);
    putLittleEndian(out, timeUs, format::kTimeSize);
    out.insert(out.end(), data, data + length);
    const uint32_t crc = crc32(out.data() + start, out.size() - start);
    putLittleEndian(out, crc, format::kCrcSize);
}

RecordScan scanRecord(const uint8_t *data, std::size_t available)
{
    if (available == 0)
        return needMore(format::kRecordOverhead + 1);
    Direction direction;
    if (!directionOfKind(data[0], direction))
        return invalid("unknown record kind " + hex(data[0]));
    if (available < format::kRecordPrefixSize)
        return needMore(format::kRecordOverhead + 1);
    const std::size_t length =
        static_cast<std::size_t>(getLittleEndian(data + format::kKindSize, format::kDataLengthSize));
    if (length == 0 || length > format::kMaxRecordData)
        return invalid("record data length " + std::to_string(length) + " outside 1.." +
                       std::to_string(format::kMaxRecordData));
    const std::size_t size = format::kRecordOverhead + length;
    if (available < size)
        return needMore(size);
    const std::size_t crcAt = format::kRecordPrefixSize + length;
    if (crc32(data, crcAt) != getLittleEndian(data + crcAt, format::kCrcSize))
        return invalid("record checksum mismatch");

    RecordScan scan;
    scan.status = RecordScan::Status::Complete;
    scan.size = size;
    scan.record.direction = direction;
    scan.record.timeUs = getLittleEndian(data + format::kKindSize + format::kDataLengthSize,
                                         format::kTimeSize);
    scan.record.bytes.assign(data + format::kRecordPrefixSize, data + crcAt);
    return scan;
}

} // namespace ronny::recording
