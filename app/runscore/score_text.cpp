#include "runscore/score_text.hpp"

#include <cstdio>

namespace ronny::runscore {

std::string describeError(const ErrorStatistics &error)
{
    if (error.samples() == 0) {
        return "no straight scored";
    }
    char text[96];
    std::snprintf(text, sizeof text, "RMS %.1f mm, peak %d mm, %.2f crossings/m", error.rmsMm(), error.peakMm(),
                  error.crossingsPerMetre());
    return text;
}

std::string describeRun(const ErrorStatistics &error)
{
    const int straights = error.stretches();
    if (error.samples() == 0) {
        return describeError(error);
    }
    char text[64];
    std::snprintf(text, sizeof text, " over %.1f m (%d straight%s)", error.lengthMm() / 1000, straights,
                  straights == 1 ? "" : "s");
    return describeError(error) + text;
}

} // namespace ronny::runscore
