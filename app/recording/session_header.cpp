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

// A value as people may read it: quoted, at most 40 bytes, control
// characters as \xNN (a header's text may hold any byte but a line break).
std::string quotedForPeople(const std::string &value)
{
    constexpr std::size_t kShown = 40;
    std::string text = "\"";
    for (std::size_t i = 0; i < value.size() && i < kShown; ++i) {
        const auto c = static_cast<unsigned char>(value[i]);
        if (c < 0x20 || c == 0x7f || c == '"' || c == '\\') {
            static const char kHex[] = "0123456789abcdef";
            text += c == '"' || c == '\\' ? std::string("\\") + static_cast<char>(c)
                                          : std::string("\\x") + kHex[c >> 4] + kHex[c & 15];
        } else {
            text += static_cast<char>(c);
        }
    }
    return text + (value.size() > kShown ? "\"..." : "\"");
}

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

// Stores one parsed line; a value that cannot be read is left unset and
// described in `unread`.
void applyLine(SessionHeader &header, const std::string &key, const std::string &value, std::string &unread)
{
    if (key == kAppVersionKey) {
        header.appVersion = value;
    } else if (key == kStartTimeKey) {
        if (const auto start = parseUtc(value))
            header.startUnixUs = *start;
        else
            unread = "the header's start_time " + quotedForPeople(value) +
                     " is not a time like 2026-05-17T09:30:00Z (the session's start is unknown)";
    } else if (key == kLinkKey) {
        header.link = value;
    } else if (key.rfind(kLinkSettingPrefix, 0) == 0 && key.size() > kLinkSettingPrefix.size()) {
        header.linkSettings.emplace_back(key.substr(kLinkSettingPrefix.size()), value);
    }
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
    HeaderWarning warning;
    scan.header = parseHeaderBody(std::string(reinterpret_cast<const char *>(data + format::kHeaderPrefixSize), bodyLength),
                                  version, &warning);
    if (!scan.header)
        return invalid(format::kHeaderPrefixSize, "header text is malformed");
    if (!warning.reason.empty()) {
        warning.at += format::kHeaderPrefixSize;
        scan.warning = std::move(warning);
    }
    scan.status = HeaderScan::Status::Complete;
    scan.size = crcAt + format::kCrcSize;
    return scan;
}

std::optional<SessionHeader> parseHeaderBody(const std::string &body, uint16_t formatVersion,
                                             HeaderWarning *warning)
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
        std::string unread;
        applyLine(header, line.substr(0, equals), line.substr(equals + 1), unread);
        if (!unread.empty() && warning) {
            warning->at = lineStart;
            warning->reason = std::move(unread);
        }
        lineStart = lineEnd + 1;
    }
    return header;
}

} // namespace ronny::recording
