// How far the robot rolls after the station's stop (0xCB) until it stands
// still, from the odometry relays (sums five times a second). The relay
// that spans the stop holds some travel from before it: that part is the
// speed of the relay before it (its distance over its interval) times the
// time from that relay to the stop, and is taken off.
#ifndef RONNY_BRINGUP_STOPPING_DISTANCE_HPP
#define RONNY_BRINGUP_STOPPING_DISTANCE_HPP

#include <cstdint>
#include <optional>

namespace ronny::bringup {

// Relays without travel that make a stop.
constexpr int kStillRelays = 3;

class StoppingDistance {
public:
    // The session times of the odometry relays and of the sent stop.
    void onOdometry(uint64_t timeUs, int distanceMm);
    void onStop(uint64_t timeUs);

    bool stopSent() const { return stopUs_.has_value(); }
    // Standing still after the stop: kStillRelays relays without travel.
    bool settled() const { return stillRelays_ >= kStillRelays; }
    // The speed before the stop, mm/s (0 until two relays came before it).
    int speedMmPerS() const;
    // Once settled and when there was travel before the stop.
    std::optional<int> stoppingMm() const;

private:
    std::optional<uint64_t> stopUs_;
    uint64_t lastUs_ = 0;     // the last relay before the stop
    uint64_t previousUs_ = 0; // and the one before it
    int lastMm_ = 0;
    int relaysBefore_ = 0;
    int travelAfterMm_ = 0;   // every relay after the stop
    int stillRelays_ = 0;
};

} // namespace ronny::bringup

#endif
