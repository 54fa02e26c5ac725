#include "model/link_stats.hpp"

namespace ronny::model {

LinkStats::LinkStats(QObject *parent) : QObject(parent) {}

void LinkStats::addError(ronny_error_kind kind)
{
    if (kind >= 0 && kind < RONNY_ERROR_KIND_COUNT) {
        ++totals_.errors[static_cast<size_t>(kind)];
    }
}

void LinkStats::sample(qint64 nowMs)
{
    if (lastSampleMs_ >= 0 && nowMs > lastSampleMs_) {
        const double seconds = static_cast<double>(nowMs - lastSampleMs_) / 1000.0;
        bytesInPerSecond_ = static_cast<double>(totals_.bytesIn - atLastSample_.bytesIn) / seconds;
        bytesOutPerSecond_ = static_cast<double>(totals_.bytesOut - atLastSample_.bytesOut) / seconds;
        messagesPerSecond_ = static_cast<double>(totals_.messages - atLastSample_.messages) / seconds;
    }
    atLastSample_ = totals_;
    lastSampleMs_ = nowMs;
    emit changed();
}

void LinkStats::reset()
{
    totals_ = TrafficCounters{};
    atLastSample_ = TrafficCounters{};
    lastSampleMs_ = -1;
    bytesInPerSecond_ = bytesOutPerSecond_ = messagesPerSecond_ = 0;
    emit changed();
}

} // namespace ronny::model
