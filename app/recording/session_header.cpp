#include "recording/session_header.hpp"

#include <algorithm>
#include <stdexcept>

#include "recording/byte_order.hpp"
#include "recording/crc32.hpp"
#include "recording/wall_clock.hpp"

namespace ronny::recording {
namespace {

// Header body keys (docs/recording-format.md).
const std::string kAppVersionKey = "app_version";
const std::string kStartTimeKey = "start_time";
const std::string kLinkKey = "link";
const std::string kLinkSettingPrefix = "link.";

bool storable(const std::string &text)
{
    return text.find_first_of(std::string("\n\r\0", 3)) == std::string::npos;
}

void addLine(std::string &body, const std::string &key, const std::string &value)
{
    if (key.empty() || !storable(key) || key.find('=') != std::string::npos)
        throw std::invalid_argument("recording header: key \"" + key + "\" cannot be stored");
    if (!storable(value))
        throw std::invalid_argument("recording header: the value of \"" + key +
                                    "\" has a line break or NUL byte");
    body += key + '=' + value + '\n';
}

std::string encodeBody(const SessionHeader &header)
{
    std::string body;
    addLine(body, kAppVersionKey, header.appVersion);
    addLine(body, kStartTimeKey, formatUtc(header.startUnixUs));
    addLine(body, kLinkKey, header.link);
    for (const auto &[key, value] : header.linkSettings)
        addLine(body, kLinkSettingPrefix + key, value);
    if (body.size() > format::kMaxHeaderBody)
        throw std::invalid_argument("recording header: the text is longer than " +
                                    std::to_string(format::kMaxHeaderBody) + " bytes");
    return body;
}

// Stores one parsed line; false when its value is malformed.
bool applyLine(SessionHeader &header, const std::string &key, const std::string &value)
{
    if (key == kAppVersionKey) {
        header.appVersion = value;
    } else if (key == kStartTimeKey) {
        auto start = parseUtc(value);
        if (!start)
            return false;
        header.startUnixUs = *start;
    } else if (key == kLinkKey) {
        header.link = value;
    } else if (key.rfind(kLinkSettingPrefix, 0) == 0 && key.size() > kLinkSettingPrefix.size()) {
        header.linkSettings.emplace_back(key.substr(kLinkSettingPrefix.size()), value);
    }
    return true;
}

} // namespace

std::optional<std::string> SessionHeader::setting(const std::string &key) const
{
    for (const auto &[name, value] : linkSettings) {
        if (name == key)
            return value;
    }
    return std::nullopt;
}

ronny_dialect SessionHeader::dialect() const
{
    const auto name = setting("dialect");
    return name && *name == "2015" ? RONNY_DIALECT_2015 : RONNY_DIALECT_STANDARD;
}

std::vector<uint8_t> encodeHeader(const SessionHeader &header, uint16_t version)
{
    const std::string body = encodeBody(header);
    std::vector<uint8_t> bytes(format::kMagic, format::kMagic + format::kMagicSize);
    putLittleEndian(bytes, version, format::kVersionSize);
    putLittleEndian(bytes, body.size(), format::kBodyLengthSize);
    bytes.insert(bytes.end(), body.begin(), body.end());
    // The CRC covers everything after the magic.
    const uint32_t crc = crc32(bytes.data() + format::kMagicSize, bytes.size() - format::kMagicSize);
    putLittleEndian(bytes, crc, format::kCrcSize);
    if (version >= format::kVersionWithHeaderCopy) {
        const std::size_t block = bytes.size();
        bytes.reserve(2 * block);
        bytes.insert(bytes.end(), bytes.begin(), bytes.begin() + static_cast<std::ptrdiff_t>(block));
    }
    return bytes;
}

bool startsWithMagic(const uint8_t *data, std::size_t available)
{
    std::size_t differing = 0;
    const std::size_t compared = std::min(available, format::kMagicSize);
    for (std::size_t i = 0; i < compared; ++i)
        differing += data[i] != static_cast<uint8_t>(format::kMagic[i]);
    return compared > differing && differing <= format::kMagicBytesMayDiffer;
}

HeaderScan scanHeaderBlock(const uint8_t *data, std::size_t available)
{
    HeaderScan scan;
    const auto invalid = [&scan](uint64_t at, std::string reason) {
        scan.status = HeaderScan::Status::Invalid;
        scan.reasonAt = at;
        scan.reason = std::move(reason);
        return scan;
    };
    if (!startsWithMagic(data, available))
        return invalid(0, "not a Ronny recording (the file does not start with \"RONNYREC\")");
    if (available < format::kHeaderPrefixSize)
        return scan; // NeedMore
    const auto version = static_cast<uint16_t>(getLittleEndian(data + format::kMagicSize, format::kVersionSize));
    const auto bodyLength = static_cast<std::size_t>(
        getLittleEndian(data + format::kMagicSize + format::kVersionSize, format::kBodyLengthSize));
    if (bodyLength > format::kMaxHeaderBody)
        return invalid(format::kMagicSize + format::kVersionSize,
                       "header length " + std::to_string(bodyLength) + " above the limit " +
                           std::to_string(format::kMaxHeaderBody));
    const std::size_t crcAt = format::kHeaderPrefixSize + bodyLength;
    if (available < crcAt + format::kCrcSize)
        return scan; // NeedMore
    if (crc32(data + format::kMagicSize, crcAt - format::kMagicSize) != getLittleEndian(data + crcAt, format::kCrcSize))
        return invalid(0, "header checksum mismatch");
    if (version < format::kOldestVersion || version > format::kVersion) {
        scan.newerVersion = version > format::kVersion;
        return invalid(format::kMagicSize, "format version " + std::to_string(version) +
                                               " is not supported (this program reads versions " +
                                               std::to_string(format::kOldestVersion) + " to " +
                                               std::to_string(format::kVersion) + ")");
    }
    scan.header = parseHeaderBody(std::string(reinterpret_cast<const char *>(data + format::kHeaderPrefixSize), bodyLength), version);
    if (!scan.header)
        return invalid(format::kHeaderPrefixSize, "header text is malformed");
    scan.status = HeaderScan::Status::Complete;
    scan.size = crcAt + format::kCrcSize;
    return scan;
}

std::optional<SessionHeader> parseHeaderBody(const std::string &body, uint16_t formatVersion)
{
    SessionHeader header;
    header.formatVersion = formatVersion;
    std::size_t lineStart = 0;
    while (lineStart < body.size()) {
        std::size_t lineEnd = body.find('\n', lineStart);
        if (lineEnd == std::string::npos)
            return std::nullopt; // every line ends with '\n'
        const std::string line = body.substr(lineStart, lineEnd - lineStart);
        const std::size_t equals = line.find('=');
        if (equals == std::string::npos || equals == 0)
            return std::nullopt;
        if (!applyLine(header, line.substr(0, equals), line.substr(equals + 1)))
            return std::nullopt;
        lineStart = lineEnd + 1;
    }
    return header;
}

} // namespace ronny::recording
