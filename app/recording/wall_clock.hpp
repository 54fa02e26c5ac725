// The session start time as the header stores it: UTC in ISO 8601 with
// microseconds, "2025-03-01T14:05:09.250000Z".
#ifndef RONNY_RECORDING_WALL_CLOCK_HPP
#define RONNY_RECORDING_WALL_CLOCK_HPP

#include <cstdint>
#include <optional>
#include <string>

namespace ronny::recording {

// Microseconds since 1970-01-01T00:00:00Z, from the system clock.
int64_t wallClockNowUs();

// Microseconds since 1970-01-01T00:00:00Z -> "YYYY-MM-DDTHH:MM:SS.ffffffZ".
std::string formatUtc(int64_t unixUs);

// The inverse; accepts 0 to 6 fraction digits ("...:09Z", "...:09.25Z").
// Nothing for any other text.
std::optional<int64_t> parseUtc(const std::string &text);

} // namespace ronny::recording

#endif
