// A scored test run: from the events of a session (live, replayed or read
// from a recording), the wall-following error the regulator saw
// (wall_error.hpp) over each straight stretch (straight_finder.hpp), and per
// straight, per regulator setting and for the whole run its RMS, peak and
// zero crossings per metre (error_statistics.hpp). Only autonomous driving
// counts: in manual mode the regulator does not steer (a session whose mode
// the station never heard counts as autonomous).
//
// The same code scores the station's live session (the tuning panel), a
// replay at its clock, the runs the overlay compares and the mission report.
// Memory is bounded: the last kMaxStraights straights are kept one by one;
// the totals count every straight.
#ifndef RONNY_RUNSCORE_RUN_SCORER_HPP
#define RONNY_RUNSCORE_RUN_SCORER_HPP

#include <cstddef>
#include <cstdint>
#include <deque>
#include <optional>
#include <utility>
#include <vector>

#include "recording/timed_event.hpp"
#include "runscore/error_statistics.hpp"
#include "runscore/regulator_gains.hpp"
#include "runscore/straight_finder.hpp"
#include "runscore/wall_error.hpp"

namespace ronny::runscore {

struct StraightScore {
    int number = 0; // 1 for the run's first straight
    Stretch stretch;
    ErrorStatistics error;
    std::optional<RegulatorGains> gains; // in force during it, when reported
};

class RunScorer {
public:
    static constexpr std::size_t kMaxStraights = 10'000;

    void apply(const recording::TimedEvent &event);
    void apply(const std::vector<recording::TimedEvent> &events);
    // The recording ended: the stretch under way counts if long enough.
    void finish();
    void clear();

    // The newest last; at most kMaxStraights.
    const std::deque<StraightScore> &straights() const { return straights_; }
    // Every straight of the run, kept or not.
    int straightCount() const { return straightCount_; }
    const ErrorStatistics &total() const { return total_; }
    // The totals per regulator setting, in the order they were first in
    // force; straights without a reported setting are not among them.
    const std::vector<std::pair<RegulatorGains, ErrorStatistics>> &byGains() const { return byGains_; }
    // The settings the robot reported last.
    std::optional<RegulatorGains> gains() const { return gains_; }
    // The latest reading's error, as the regulator saw it.
    std::optional<WallErrorSample> latest() const { return latest_; }

private:
    void onReading(uint64_t timeUs, const std::array<uint16_t, RONNY_IR_COUNT> &mm);
    void onOdometry(uint64_t timeUs, int distanceMm, int rotationDeg);
    void onManual(bool manual);
    void end(const std::optional<Stretch> &stretch);
    void keepSamplesUpTo(uint64_t timeUs);
    void dropOpenStretch();

    WallError wallError_;
    StraightFinder finder_;
    bool manual_ = false;
    std::optional<RegulatorGains> gains_;
    std::optional<RegulatorGains> openGains_; // in force when the open stretch began
    std::optional<WallErrorSample> latest_;
    // The open stretch's samples up to its last odometry within the band,
    // and those after it, which a turn may still cut off.
    ErrorStatistics open_;
    std::vector<int> tail_;
    std::vector<uint64_t> tailTimes_;
    std::deque<StraightScore> straights_;
    int straightCount_ = 0;
    ErrorStatistics total_;
    std::vector<std::pair<RegulatorGains, ErrorStatistics>> byGains_;
};

} // namespace ronny::runscore

#endif
