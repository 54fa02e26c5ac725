// How far the robot rolls after the station's stop (0xCB) until it stands
// still, from the odometry that reaches the station (the communication
// unit's sums, five times a second, or the sensor unit's own reports, many
// to a chunk of bytes and so to one time). Reports of one time count as
// one sample. The first sample after the stop holds some travel from
// before it: that part is the speed before the stop (the travel of the
// samples over the last kSpeedWindowUs or more, over their time) times
// the time from the last sample to the stop, and is taken off. No empty
// sums are relayed, so standing still is a time without odometry.
#ifndef RONNY_BRINGUP_STOPPING_DISTANCE_HPP
#define RONNY_BRINGUP_STOPPING_DISTANCE_HPP

#include <cstdint>
#include <deque>
#include <optional>

namespace ronny::bringup {

// Three relay periods without travel make a stop.
constexpr uint64_t kStillUs = 600'000;
// The speed before the stop is taken over at least this long.
constexpr uint64_t kSpeedWindowUs = 200'000;

// The odometry of one time: travel in mm.
struct StoppingDistanceSample {
    uint64_t timeUs;
    int mm;
};

class StoppingDistance {
public:
    // The session times of the odometry as it arrived, and of the stop as
    // the robot's reports show it: the time the stop was sent plus the
    // link's round trip (the stop takes one way to the robot, the reports
    // of that moment the other way back).
    void onOdometry(uint64_t timeUs, int distanceMm);
    void onStop(uint64_t timeUs);
    // The session's clock (any message's time).
    void onTime(uint64_t timeUs);

    bool stopSent() const { return stopUs_.has_value(); }
    // Standing still after the stop: kStillUs without travel.
    bool settled() const { return settled_; }
    // The speed before the stop, mm/s (0 until two relays came before it).
    int speedMmPerS() const;
    // Once settled and when there was travel before the stop.
    std::optional<int> stoppingMm() const;

private:
    std::optional<uint64_t> stopUs_;
    std::deque<StoppingDistanceSample> before_; // the samples before the stop, the last kSpeedWindowUs and one more
    int travelAfterMm_ = 0;     // every report after the stop
    uint64_t lastTravelUs_ = 0; // the stop, or the last relay with travel after it
    bool settled_ = false;
};

} // namespace ronny::bringup

#endif
