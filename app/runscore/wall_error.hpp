// The wall-following error the robot's regulator sees, from the readings
// the station receives: e = xv - xh while both sides are usable, xv - 140 or
// 140 - xh with one, nothing with none (docs/firmware-control.md, the PD
// wall regulator). It is the control unit's own code
// (firmware/core/control/control_regulator.c) that computes it here, so the
// rules cannot drift apart.
//
// The robot samples every 40 ms; the communication unit relays every fifth
// reading (200 ms apart), so the usable-side rule's rates (350 mm/s at most)
// are taken over the time between the readings the station has, and never
// over less than the relay's period: readings that come bunched (the link
// or a busy station held them back) were still measured 200 ms apart. A
// side that opens (a corner) reads above 300 mm at once, which both see
// alike.
#ifndef RONNY_RUNSCORE_WALL_ERROR_HPP
#define RONNY_RUNSCORE_WALL_ERROR_HPP

#include <array>
#include <cstdint>
#include <optional>

#include "core/comm/relay.h"
#include "core/control/control_regulator.h"

namespace ronny::runscore {

struct WallErrorSample {
    uint64_t timeUs = 0;
    int errorMm = 0;         // e; 0 when no side is usable
    bool leftUsable = false;
    bool rightUsable = false;
    // Whether the regulator steers by e at all (a side is usable).
    bool regulated() const { return leftUsable || rightUsable; }
};

class WallError {
public:
    // A gap longer than this between readings (a lost link, a pause) takes
    // no rate across it: the robot's regulator restarts after standing too.
    static constexpr uint64_t kRestartGapUs = 1'000'000;
    // The robot's time between two relayed readings.
    static constexpr uint64_t kRelayPeriodMs = uint64_t{RELAY_SENSOR_EVERY} * CONTROL_REGULATOR_SAMPLE_MS;

    WallError();

    // One reading of the five IR sensors (0x40 / 0xB0 order, mm) at timeUs.
    WallErrorSample sample(uint64_t timeUs, const std::array<uint16_t, RONNY_IR_COUNT> &mm);
    // Forgets the previous reading (the robot stood, turned or restarted).
    void restart();

private:
    control_regulator regulator_{};
    std::optional<uint64_t> previousUs_;
};

} // namespace ronny::runscore

#endif
