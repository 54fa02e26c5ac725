// A score in words, the same wherever it is shown (the tuning panel, the
// runs side by side, the session list, the mission report):
// "RMS 11.5 mm, peak 30 mm, 0.74 crossings/m over 17.5 m (5 straights)".
#ifndef RONNY_RUNSCORE_SCORE_TEXT_HPP
#define RONNY_RUNSCORE_SCORE_TEXT_HPP

#include <string>

#include "runscore/error_statistics.hpp"

namespace ronny::runscore {

// "RMS 11.5 mm, peak 30 mm, 0.74 crossings/m"; "no straight scored" when
// it holds no sample.
std::string describeError(const ErrorStatistics &error);
// describeError with " over 17.5 m (5 straights)".
std::string describeRun(const ErrorStatistics &error);

} // namespace ronny::runscore

#endif
