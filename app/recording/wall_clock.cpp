#include "recording/wall_clock.hpp"

#include <chrono>
#include <cstdio>
#include <ctime>

namespace ronny::recording {
namespace {

constexpr int64_t kMicrosPerSecond = 1000000;

// Reads exactly `count` decimal digits at text[pos]; nothing if any is not a digit.
std::optional<int> digits(const std::string &text, std::size_t pos, std::size_t count)
{
    if (pos + count > text.size())
        return std::nullopt;
    int value = 0;
    for (std::size_t i = pos; i < pos + count; ++i) {
        if (text[i] < '0' || text[i] > '9')
            return std::nullopt;
        value = value * 10 + (text[i] - '0');
    }
    return value;
}

bool separatorsAt(const std::string &text)
{
    return text.size() >= 20 && text[4] == '-' && text[7] == '-' && text[10] == 'T' &&
           text[13] == ':' && text[16] == ':';
}

// Fraction digits after the seconds, up to the closing 'Z', as microseconds.
std::optional<int64_t> fractionUs(const std::string &text)
{
    std::size_t pos = 19;
    int64_t micros = 0;
    int64_t scale = kMicrosPerSecond;
    if (text[pos] == '.') {
        ++pos;
        std::size_t begin = pos;
        while (pos < text.size() && text[pos] >= '0' && text[pos] <= '9' && pos - begin < 6) {
            scale /= 10;
            micros += (text[pos] - '0') * scale;
            ++pos;
        }
    }
    if (pos + 1 != text.size() || text[pos] != 'Z')
        return std::nullopt;
    return micros;
}

} // namespace

int64_t wallClockNowUs()
{
    using namespace std::chrono;
    return duration_cast<microseconds>(system_clock::now().time_since_epoch()).count();
}

std::string formatUtc(int64_t unixUs)
{
    // Floor division, so times before 1970 still get a fraction in 0..999999.
    int64_t seconds = unixUs / kMicrosPerSecond;
    int64_t micros = unixUs % kMicrosPerSecond;
    if (micros < 0) {
        micros += kMicrosPerSecond;
        --seconds;
    }
    const std::time_t time = static_cast<std::time_t>(seconds);
    std::tm parts{};
    if (!gmtime_r(&time, &parts))
        return "invalid";
    char text[48];
    std::snprintf(text, sizeof text, "%04d-%02d-%02dT%02d:%02d:%02d.%06dZ", parts.tm_year + 1900,
                  parts.tm_mon + 1, parts.tm_mday, parts.tm_hour, parts.tm_min, parts.tm_sec,
                  static_cast<int>(micros));
    return text;
}

std::optional<int64_t> parseUtc(const std::string &text)
{
    if (!separatorsAt(text))
        return std::nullopt;
    auto year = digits(text, 0, 4), month = digits(text, 5, 2), day = digits(text, 8, 2);
    auto hour = digits(text, 11, 2), minute = digits(text, 14, 2), second = digits(text, 17, 2);
    auto micros = fractionUs(text);
    if (!year || !month || !day || !hour || !minute || !second || !micros)
        return std::nullopt;
    if (*month < 1 || *month > 12 || *day < 1 || *day > 31 || *hour > 23 || *minute > 59 ||
        *second > 60)
        return std::nullopt;
    std::tm parts{};
    parts.tm_year = *year - 1900;
    parts.tm_mon = *month - 1;
    parts.tm_mday = *day;
    parts.tm_hour = *hour;
    parts.tm_min = *minute;
    parts.tm_sec = *second;
    const int64_t seconds = static_cast<int64_t>(timegm(&parts));
    return seconds * kMicrosPerSecond + *micros;
}

} // namespace ronny::recording
