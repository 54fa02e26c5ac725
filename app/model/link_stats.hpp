// Traffic counters of the current link and their rates per second, for the
// status bar. Rates are computed when sample() is called (once a second by the
// station; tests call it with their own clock).
#ifndef RONNY_MODEL_LINK_STATS_HPP
#define RONNY_MODEL_LINK_STATS_HPP

#include <QObject>
#include <array>

#include "protocol/ronny_protocol.h"

namespace ronny::model {

struct TrafficCounters {
    qint64 bytesIn = 0;
    qint64 bytesOut = 0;
    qint64 messages = 0;
    qint64 suspect = 0; // frames with readings no robot can produce
    std::array<qint64, RONNY_ERROR_KIND_COUNT> errors{};
    qint64 droppedEvents = 0; // decoded while the GUI thread was behind, not shown (still recorded)
};

class LinkStats : public QObject {
    Q_OBJECT
public:
    explicit LinkStats(QObject *parent = nullptr);

    void addBytesIn(qint64 bytes) { totals_.bytesIn += bytes; }
    void addBytesOut(qint64 bytes) { totals_.bytesOut += bytes; }
    void addMessages(qint64 messages) { totals_.messages += messages; }
    void addError(ronny_error_kind kind);
    void addDroppedEvents(qint64 events) { totals_.droppedEvents += events; }
    void addSuspect() { ++totals_.suspect; }

    const TrafficCounters &totals() const { return totals_; }
    double bytesInPerSecond() const { return bytesInPerSecond_; }
    double bytesOutPerSecond() const { return bytesOutPerSecond_; }
    double messagesPerSecond() const { return messagesPerSecond_; }

    // Computes the rates since the previous sample; the first call only sets
    // the starting point. Emits changed().
    void sample(qint64 nowMs);
    // Zero everything (a new link was attached).
    void reset();

signals:
    void changed();

private:
    TrafficCounters totals_;
    TrafficCounters atLastSample_;
    qint64 lastSampleMs_ = -1;
    double bytesInPerSecond_ = 0;
    double bytesOutPerSecond_ = 0;
    double messagesPerSecond_ = 0;
};

} // namespace ronny::model

#endif
