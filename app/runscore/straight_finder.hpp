// Where the robot drove straight ahead, from the odometry it sends (0x41:
// the distance and the rotation since the previous one, relayed at 5 Hz or
// more often, summed). A straight stretch is forward driving whose heading
// stays within kStraightDeg of the heading it began with; it ends where the
// heading leaves that band for good (a turn in place, an arc through a
// corner), where the robot reverses, or when no odometry came for kStillUs
// (the robot stands: the relay sends nothing while nothing is summed).
// Stretches shorter than kMinLengthMm are no stretch: a square's worth of
// driving at least is needed to tell how the regulator holds the line.
//
// The regulator's own corrections swing the heading by a few degrees; an
// arc turns about 0.29 degree per mm and so leaves the band within 30 mm,
// so the band holds straights and ends at turns whatever the relay's rate.
#ifndef RONNY_RUNSCORE_STRAIGHT_FINDER_HPP
#define RONNY_RUNSCORE_STRAIGHT_FINDER_HPP

#include <cstdint>
#include <optional>

namespace ronny::runscore {

struct Stretch {
    uint64_t beginUs = 0; // the odometry that began it (the movement before it)
    uint64_t endUs = 0;   // the last odometry within the band
    double lengthMm = 0;  // driven from beginUs to endUs
};

class StraightFinder {
public:
    static constexpr int kStraightDeg = 8;
    static constexpr uint64_t kStillUs = 600'000;
    static constexpr double kMinLengthMm = 300.0;

    // One odometry message; a stretch it ended, if any.
    std::optional<Stretch> odometry(uint64_t timeUs, int distanceMm, int rotationDeg);
    // Time passes without odometry (a reading came at timeUs): ends the
    // stretch when the robot has stood for kStillUs.
    std::optional<Stretch> tick(uint64_t timeUs);
    // Nothing more of this drive comes (the end of a recording, the switch
    // to manual, a reset): the stretch so far, if long enough.
    std::optional<Stretch> finish();

    // Inside a stretch now (its samples may still be cut off at its end).
    bool driving() const { return open_.has_value(); }
    // Where the open stretch began.
    std::optional<uint64_t> openSinceUs() const;

private:
    struct Open {
        Stretch stretch;
        int headingDeg = 0;        // the heading it moved off with
        double lengthToNowMm = 0;  // driven since beginUs, to the latest odometry
    };
    std::optional<Stretch> close();
    void begin(uint64_t timeUs, int distanceMm, int rotationDeg);

    std::optional<Open> open_;
    int headingDeg_ = 0; // summed rotation, clockwise positive
    std::optional<uint64_t> lastOdometryUs_;
};

} // namespace ronny::runscore

#endif
