// Repaints a widget at most 30 times a second however often its model
// changes: the requests of a burst (a sensor frame, odometry, positions, each
// arriving in its own batch) are gathered into one update() of the region
// they touched. The first request after a quiet spell repaints on the next
// turn of the event loop, so a single change shows without delay.
#ifndef RONNY_WIDGETS_PAINT_THROTTLE_HPP
#define RONNY_WIDGETS_PAINT_THROTTLE_HPP

#include <QElapsedTimer>
#include <QObject>
#include <QRegion>
#include <QTimer>

class QWidget;

namespace ronny::widgets {

class PaintThrottle : public QObject {
    Q_OBJECT
public:
    // 30 Hz: smoother than the robot's 5 Hz sensor frames, cheaper than
    // repainting on every odometry message.
    static constexpr int kIntervalMs = 33;

    explicit PaintThrottle(QWidget *widget);

    // Repaint all of the widget, or only `rect`, soon.
    void request();
    void request(const QRect &rect);
    // Repaints handed to the widget so far.
    int flushCount() const { return flushes_; }

private:
    void schedule();
    void flush();

    QWidget *widget_;
    QTimer timer_;
    QElapsedTimer sinceFlush_;
    QRegion pending_;
    bool whole_ = false;
    int flushes_ = 0;
};

} // namespace ronny::widgets

#endif
