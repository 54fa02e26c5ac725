// The sensors over time, for the history plot: the five IR distances of
// every sensor message and the distance driven after every odometry message,
// with their session times. Out-of-range readings (0 below, 65535 above the
// sensor's range) are kept as gaps (NaN), never as values.
//
// It also notes the outages: the robot sends sensor data at 5 Hz, so a
// silence of more than a second between two messages (a link that went
// quiet or was lost, live or in a replay) is an outage the plot must not
// draw a line across.
//
// It keeps at most `bufferSeconds` of the newest data (the user sets it:
// seconds up to a whole session), and at most kMaxPointsPerSeries points per
// series (about 8 MB each): the oldest go first when a flood of messages
// would exceed it within the seconds. Beside each series it keeps the
// extremes of every block of points (model/series_extremes.hpp), 2 to 3 %
// more, so that the plot's repaints do not walk every point.
#ifndef RONNY_MODEL_SENSOR_HISTORY_HPP
#define RONNY_MODEL_SENSOR_HISTORY_HPP

#include <QObject>
#include <QPointF>
#include <QString>
#include <array>
#include <vector>

#include "model/series_extremes.hpp"
#include "protocol/ronny_message.hpp"

namespace ronny::model {

class SensorHistory : public QObject {
    Q_OBJECT
public:
    // Series 0..4: the IR sensors in protocol order; 5: distance driven.
    static constexpr int kIrSeries = RONNY_IR_COUNT;
    static constexpr int kDrivenSeries = kIrSeries;
    static constexpr int kSeriesCount = kIrSeries + 1;
    static constexpr double kWholeSession = 1e12; // a buffer that never drops data by age
    // Sensor messages come at 5 to 50 Hz: 524,288 points hold 3 hours at 50 Hz.
    static constexpr std::size_t kMaxPointsPerSeries = 512 * 1024;
    // A series reaching this many points reserves room for the budget.
    static constexpr std::size_t kReserveFrom = 4096;
    // Longer silences between two messages are outages.
    static constexpr double kOutageSeconds = 1.0;

    struct Outage {
        double from; // the last message before the silence
        double to;   // the first message after it
    };

    explicit SensorHistory(QObject *parent = nullptr);

    static QString seriesName(int series);

    // Adds what the event says at session time `seconds` (non-decreasing).
    void add(double seconds, const ronny::Event &event);
    // Oldest first.
    const std::vector<Outage> &outages() const { return outages_; }
    // Whether an outage lies between two times (from <= to).
    bool outageBetween(double from, double to) const;
    void clear();

    void setBufferSeconds(double seconds);
    double bufferSeconds() const { return bufferSeconds_; }

    // Points (x = seconds, y = millimetres or NaN for a gap), oldest first.
    const std::vector<QPointF> &series(int series) const { return series_[static_cast<std::size_t>(series)]; }
    // The lowest and highest values of series(series)[from, to), and whether
    // a gap lies there, without walking every point.
    SeriesExtremes::Extremes extremes(int series, std::size_t from, std::size_t to) const
    {
        return extremes_[static_cast<std::size_t>(series)].in(this->series(series), from, to);
    }
    // The value at `seconds`: the last point at or before it (NaN when none or a gap).
    double valueAt(int series, double seconds) const;
    double firstTime() const;
    double lastTime() const;
    bool isEmpty() const;

    // The rows of `ronny export --csv` for the sensor messages between from
    // and to (inclusive): time, the five distances (empty when out of
    // range), the distance driven so far.
    QString csv(double from, double to) const;

signals:
    void changed();

private:
    void addDistances(double seconds, const std::array<uint16_t, RONNY_IR_COUNT> &mm);
    void addDriven(double seconds, int distanceMm);
    void append(int series, double seconds, double value);
    void dropOldest(std::size_t series, std::size_t count);
    void dropOld();

    void noteMessageAt(double seconds);

    std::array<std::vector<QPointF>, kSeriesCount> series_;
    std::array<SeriesExtremes, kSeriesCount> extremes_;
    std::vector<Outage> outages_;
    double lastMessageSeconds_ = -1;
    double drivenMm_ = 0;
    double bufferSeconds_ = 600;
};

} // namespace ronny::model

#endif
