#include "model/sensor_history.hpp"

#include <QTextStream>
#include <algorithm>
#include <cmath>
#include <limits>

#include "model/ir_sensors.hpp"

namespace ronny::model {

namespace {
constexpr double kGap = std::numeric_limits<double>::quiet_NaN();

// The first point at or after `seconds`.
std::vector<QPointF>::const_iterator firstAtOrAfter(const std::vector<QPointF> &points, double seconds)
{
    return std::lower_bound(points.begin(), points.end(), seconds,
                            [](const QPointF &point, double t) { return point.x() < t; });
}
} // namespace

SensorHistory::SensorHistory(QObject *parent) : QObject(parent) {}

QString SensorHistory::seriesName(int series)
{
    if (series == kDrivenSeries) {
        return tr("distance driven");
    }
    return irSensorName(series);
}

void SensorHistory::add(double seconds, const ronny::Event &event)
{
    if (event.isError) {
        return;
    }
    noteMessageAt(seconds);
    switch (ronny::idOf(event.message)) {
    case RONNY_MSG_SENSOR_RELAY:
        addDistances(seconds, as<RONNY_MSG_SENSOR_RELAY>(event.message).mm);
        break;
    case RONNY_MSG_SENSOR_READINGS:
        addDistances(seconds, as<RONNY_MSG_SENSOR_READINGS>(event.message).mm);
        break;
    case RONNY_MSG_ODOMETRY:
        addDriven(seconds, as<RONNY_MSG_ODOMETRY>(event.message).distance_mm);
        break;
    case RONNY_MSG_ODOMETRY_2015:
        addDriven(seconds, as<RONNY_MSG_ODOMETRY_2015>(event.message).distance_mm);
        break;
    default:
        return;
    }
    dropOld();
    emit changed();
}

void SensorHistory::noteMessageAt(double seconds)
{
    if (lastMessageSeconds_ >= 0 && seconds - lastMessageSeconds_ > kOutageSeconds) {
        outages_.push_back({lastMessageSeconds_, seconds});
    }
    lastMessageSeconds_ = seconds;
}

bool SensorHistory::outageBetween(double from, double to) const
{
    // The first outage that ends after `from`: it is between when it also
    // starts before `to`.
    const auto it = std::upper_bound(outages_.begin(), outages_.end(), from,
                                     [](double t, const Outage &outage) { return t < outage.to; });
    return it != outages_.end() && it->from >= from && it->to <= to;
}

void SensorHistory::addDistances(double seconds, const std::array<uint16_t, RONNY_IR_COUNT> &mm)
{
    for (int sensor = 0; sensor < kIrSeries; ++sensor) {
        const uint16_t value = mm[static_cast<std::size_t>(sensor)];
        const bool inRange = classifyIrReading(value) == IrReading::InRange;
        append(sensor, seconds, inRange ? value : kGap);
    }
}

void SensorHistory::addDriven(double seconds, int distanceMm)
{
    drivenMm_ += distanceMm;
    append(kDrivenSeries, seconds, drivenMm_);
}

void SensorHistory::append(int series, double seconds, double value)
{
    auto &points = series_[static_cast<std::size_t>(series)];
    if (points.size() == kReserveFrom) {
        // Growing by doubling to the point budget would copy all five IR
        // series in the same batch (they grow in step): 25 ms of the GUI
        // thread at once under a flood. A series this long is in a flood or a
        // long session, and takes its whole budget in one go; the pages are
        // only resident once points fill them.
        points.reserve(kMaxPointsPerSeries + 1);
    }
    points.emplace_back(seconds, value);
    extremes_[static_cast<std::size_t>(series)].appended(points);
}

void SensorHistory::dropOldest(std::size_t series, std::size_t count)
{
    auto &points = series_[series];
    points.erase(points.begin(), points.begin() + static_cast<std::ptrdiff_t>(count));
    extremes_[series].droppedOldest(count);
}

void SensorHistory::clear()
{
    for (auto &points : series_) {
        points.clear();
    }
    for (auto &extremes : extremes_) {
        extremes.clear();
    }
    outages_.clear();
    lastMessageSeconds_ = -1;
    drivenMm_ = 0;
    emit changed();
}

void SensorHistory::setBufferSeconds(double seconds)
{
    bufferSeconds_ = std::max(1.0, seconds);
    dropOld();
    emit changed();
}

void SensorHistory::dropOld()
{
    const double oldest = lastTime() - bufferSeconds_;
    for (std::size_t series = 0; series < series_.size(); ++series) {
        const auto &points = series_[series];
        // Erasing in bulk (a tenth of the buffer at a time) keeps adding cheap.
        if (!points.empty() && points.front().x() < oldest - bufferSeconds_ / 10) {
            dropOldest(series, static_cast<std::size_t>(firstAtOrAfter(points, oldest) - points.begin()));
        }
        // The point budget: a flood must not fill the memory within the seconds.
        if (points.size() > kMaxPointsPerSeries) {
            dropOldest(series, kMaxPointsPerSeries / 8);
        }
    }
    const auto kept = std::find_if(outages_.begin(), outages_.end(),
                                   [oldest](const Outage &outage) { return outage.to >= oldest; });
    outages_.erase(outages_.begin(), kept);
}

double SensorHistory::valueAt(int series, double seconds) const
{
    const auto &points = this->series(series);
    auto after = std::upper_bound(points.begin(), points.end(), seconds,
                                  [](double t, const QPointF &point) { return t < point.x(); });
    return after == points.begin() ? kGap : std::prev(after)->y();
}

double SensorHistory::firstTime() const
{
    double first = std::numeric_limits<double>::infinity();
    for (const auto &points : series_) {
        if (!points.empty()) {
            first = std::min(first, points.front().x());
        }
    }
    return std::isinf(first) ? 0 : first;
}

double SensorHistory::lastTime() const
{
    double last = 0;
    for (const auto &points : series_) {
        if (!points.empty()) {
            last = std::max(last, points.back().x());
        }
    }
    return last;
}

bool SensorHistory::isEmpty() const
{
    return std::all_of(series_.begin(), series_.end(), [](const auto &points) { return points.empty(); });
}

QString SensorHistory::csv(double from, double to) const
{
    QString text;
    QTextStream out(&text);
    out << "t_s,left_rear_mm,left_front_mm,right_front_mm,right_rear_mm,front_mm,driven_mm\n";
    const auto &first = series_[0];
    for (auto it = firstAtOrAfter(first, from); it != first.end() && it->x() <= to; ++it) {
        const std::size_t row = static_cast<std::size_t>(it - first.begin());
        out << QString::number(it->x(), 'f', 6);
        for (int sensor = 0; sensor < kIrSeries; ++sensor) {
            const double mm = series_[static_cast<std::size_t>(sensor)][row].y();
            out << ',';
            if (!std::isnan(mm)) {
                out << static_cast<int>(mm);
            }
        }
        const double driven = valueAt(kDrivenSeries, it->x());
        out << ',' << static_cast<qint64>(std::isnan(driven) ? 0 : driven) << '\n';
    }
    return text;
}

} // namespace ronny::model
