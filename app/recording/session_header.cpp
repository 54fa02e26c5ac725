#include "recording/session_header.hpp"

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

std::vector<uint8_t> encodeHeader(const SessionHeader &header)
{
    const std::string body = encodeBody(header);
    std::vector<uint8_t> bytes(format::kMagic, format::kMagic + format::kMagicSize);
    putLittleEndian(bytes, format::kVersion, format::kVersionSize);
    putLittleEndian(bytes, body.size(), format::kBodyLengthSize);
    bytes.insert(bytes.end(), body.begin(), body.end());
    // The CRC covers everything after the magic.
    const uint32_t crc = crc32(bytes.data() + format::kMagicSize, bytes.size() - format::kMagicSize);
    putLittleEndian(bytes, crc, format::kCrcSize);
    return bytes;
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
