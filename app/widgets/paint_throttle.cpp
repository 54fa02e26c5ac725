#include "widgets/paint_throttle.hpp"

#include <QWidget>
#include <algorithm>

namespace ronny::widgets {

PaintThrottle::PaintThrottle(QWidget *widget) : QObject(widget), widget_(widget)
{
    timer_.setSingleShot(true);
    timer_.setTimerType(Qt::PreciseTimer);
    connect(&timer_, &QTimer::timeout, this, &PaintThrottle::flush);
}

void PaintThrottle::request()
{
    whole_ = true;
    schedule();
}

void PaintThrottle::request(const QRect &rect)
{
    if (!whole_) {
        pending_ += rect;
    }
    schedule();
}

void PaintThrottle::schedule()
{
    if (timer_.isActive()) {
        return;
    }
    const qint64 since = sinceFlush_.isValid() ? sinceFlush_.elapsed() : kIntervalMs;
    timer_.start(static_cast<int>(std::max<qint64>(0, kIntervalMs - since)));
}

void PaintThrottle::flush()
{
    sinceFlush_.start();
    ++flushes_;
    if (whole_) {
        widget_->update();
    } else if (!pending_.isEmpty()) {
        widget_->update(pending_);
    }
    whole_ = false;
    pending_ = QRegion();
}

} // namespace ronny::widgets
