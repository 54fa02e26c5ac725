// Measuring the station's pose estimate against the simulator's truth: what
// the truth tests share. A run is what the PC received (chunks of bytes with
// their times) and the true pose sampled as the robot moved, each sample
// with the number of bytes the PC had been given by then; the estimate is
// compared with the truth at every sample, fed exactly the bytes the robot
// had sent by that moment, so the link's delay (a pty, a busy machine) is not
// counted against it.
#ifndef RONNY_TESTS_SUPPORT_POSE_TRUTH_HPP
#define RONNY_TESTS_SUPPORT_POSE_TRUTH_HPP

#include <cstdint>
#include <string>
#include <vector>

#include "pose/pose.hpp"
#include "protocol/ronny_protocol.h"
#include "sim/robot_frame.hpp"

namespace ronny::pose::test {

// The bounds of issue 24: 100 mm and 10 degrees in manual mode at every
// moment; half a square in autonomous mode.
inline constexpr double kManualPositionMm = 100.0;
inline constexpr double kManualHeadingDeg = 10.0;
inline constexpr double kMissionPositionMm = 200.0;

struct Chunk {
    double timeS = 0.0;
    std::vector<uint8_t> bytes;
};

struct TruthSample {
    double simS = 0.0;
    uint64_t pcBytes = 0; // bytes the PC had been given when the robot was here
    sim::MapPose pose;
    int collisions = 0;
};

struct TrackErrors {
    int samples = 0;          // samples compared (a pose was known)
    int unknownWhileMoved = 0; // samples without a pose after the robot had moved
    double maxPositionMm = 0.0;
    double rmsPositionMm = 0.0;
    double maxHeadingDeg = 0.0;
    double rmsHeadingDeg = 0.0;
    double worstPositionAtS = 0.0;
    double worstHeadingAtS = 0.0;
    // "max 12 mm (at 3.2 s), rms 5 mm; heading max 6.1 deg (at 2.0 s), rms 1.9 deg; 5000 samples"
    std::string describe() const;
};

// The estimate of a station fed `chunks` (in `dialect`) against `truth`.
// Speeds are checked as for a link over a wire when `speedChecked`.
TrackErrors measureEstimate(const std::vector<Chunk> &chunks, const std::vector<TruthSample> &truth,
                            ronny_dialect dialect, bool speedChecked);

// One row of `ronny export --track`.
struct TrackRow {
    double timeS = 0.0;
    Pose pose;
};
// Parses the CSV `ronny export --track` writes; throws std::runtime_error on
// a malformed line.
std::vector<TrackRow> parseTrackCsv(const std::string &csv);

// The rows `ronny export --track` writes for `chunks`, worked out here with
// the same estimator (one per message that changed the pose).
std::vector<TrackRow> expectedTrack(const std::vector<Chunk> &chunks, ronny_dialect dialect, bool speedChecked);

// The exported track against `truth`: at each sample, the last row at or
// before the time the PC had the sample's bytes (`chunks` tell when).
TrackErrors measureTrack(const std::vector<TrackRow> &track, const std::vector<Chunk> &chunks,
                         const std::vector<TruthSample> &truth);

// Parses the truth file of `ronny sim --truth` / `ronny-emu serve --truth`.
std::vector<TruthSample> parseTruthCsv(const std::string &csv);

} // namespace ronny::pose::test

#endif
