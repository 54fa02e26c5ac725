// The distance the robot drove as a function of session time, from its
// odometry messages (0x41). Each message carries what was driven since the
// previous one (the communication unit relays every 2 ms, so each of the
// sensor unit's messages on its own; the 2015 unit sums 100 mm),
// so the robot is taken to drive at a steady speed between two messages:
// that times an event between messages to a fraction of the relay period,
// which is how the station times the start line (line_crossing.hpp). After
// a pause longer than a relay takes while moving, the first message carries
// only what was driven at its end: a message's distance is spread over at
// most `longestRelayUs` before it.
#ifndef RONNY_MISSION_ODOMETER_HPP
#define RONNY_MISSION_ODOMETER_HPP

#include <cstddef>
#include <cstdint>
#include <deque>
#include <optional>

namespace ronny::mission {

class Odometer {
public:
    // The crossings look back a few seconds: 4096 messages are 8 s at the
    // comm unit's most (a relay each 2 ms), some 14 m of driving.
    static constexpr std::size_t kKeptMessages = 4096;
    // The comm unit relays at most every 2 ms, a message per 5 encoder ticks
    // of a wheel, many a second while the robot moves (firmware/core/comm/relay.h);
    // the 2015 unit once 100 mm are summed, under half a second at the
    // speeds of its mission (PWM 135 forward, docs/reference/2015-system.md 4.2).
    static constexpr uint64_t kLongestRelayUs = 300'000;
    static constexpr uint64_t kLongestRelay2015Us = 500'000;

    // A message at timeUs (in session time order) with its signed distance.
    void add(uint64_t timeUs, int distanceMm, uint64_t longestRelayUs = kLongestRelayUs);
    // The signed sum of every message so far.
    double totalMm() const { return total_; }
    bool empty() const { return samples_.empty(); }

    // The distance at timeUs; empty until a message after timeUs arrived.
    std::optional<double> distanceAt(uint64_t timeUs) const;
    // The first time at or after afterUs at which the distance reached mm;
    // empty while it has not.
    std::optional<uint64_t> timeWhen(double mm, uint64_t afterUs) const;
    // The last time before beforeUs at which the distance was still at
    // most mm (the end of a pause at that distance, say); empty when the
    // kept messages do not reach back that far.
    std::optional<uint64_t> lastTimeAtMost(double mm, uint64_t beforeUs) const;
    // Where the drive going on at timeUs began: the end of the last pause
    // before it (a message slower than kMovingMmPerS, or a gap longer than a
    // relay takes while moving); empty when the kept messages show none.
    std::optional<uint64_t> driveBegan(uint64_t timeUs) const;
    static constexpr double kMovingMmPerS = 100.0;

    void clear();

private:
    struct Sample {
        uint64_t timeUs;
        uint64_t movingFromUs; // its distance was driven from here to timeUs
        double totalMm;        // the sum after this message
        double stepMm;         // this message's distance
    };

    std::deque<Sample> samples_;
    double total_ = 0;
};

} // namespace ronny::mission

#endif
