// How well the regulator held the robot on the line over some stretch of
// driving: the RMS and the peak of the wall-following error, and how often
// it swung from one side to the other (zero crossings of e per metre
// driven). Samples where no side was usable are not counted: the regulator
// did not steer by e then.
#ifndef RONNY_RUNSCORE_ERROR_STATISTICS_HPP
#define RONNY_RUNSCORE_ERROR_STATISTICS_HPP

#include <cstdint>

namespace ronny::runscore {

class ErrorStatistics {
public:
    // One regulated sample of e (mm), in time order within one stretch.
    void add(int errorMm);
    // The stretch the samples so far belong to ended, having driven
    // lengthMm: the next sample's sign is not compared with this one's.
    void endStretch(double lengthMm);
    // Everything of `other` (its stretches ended) added to this.
    void merge(const ErrorStatistics &other);

    int samples() const { return samples_; }
    // Stretches ended (straights), and the length driven in them.
    int stretches() const { return stretches_; }
    double lengthMm() const { return lengthMm_; }
    // 0 without samples.
    double rmsMm() const;
    int peakMm() const { return peakMm_; }
    int zeroCrossings() const { return crossings_; }
    // 0 when nothing was driven.
    double crossingsPerMetre() const;

private:
    int samples_ = 0;
    int stretches_ = 0;
    double sumOfSquares_ = 0;
    int peakMm_ = 0;
    int crossings_ = 0;
    double lengthMm_ = 0;
    int lastSign_ = 0; // of the last non-zero sample of the open stretch
};

} // namespace ronny::runscore

#endif
