#include "tests/bench/plot_bench.hpp"

#include <QElapsedTimer>
#include <QImage>
#include <QPainter>
#include <algorithm>
#include <cstdio>
#include <vector>

#include "model/sensor_history.hpp"
#include "tests/support/event_loop.hpp"
#include "tests/support/robot_frames.hpp"
#include "widgets/sensor_plot.hpp"

using namespace ronny::model;
using namespace ronny::widgets;

namespace ronny::test {

namespace {
ronny::Event decoded(const QByteArray &frame)
{
    ronny::Decoder decoder(RONNY_DIALECT_STANDARD);
    std::vector<ronny::Event> events;
    decoder.feed(reinterpret_cast<const uint8_t *>(frame.constData()), static_cast<std::size_t>(frame.size()), events);
    return events.front();
}

// 30 minutes at the relay rate: sensor relays at 5 Hz, odometry at 10 Hz,
// with out-of-range readings now and then.
void fillThirtyMinutes(SensorHistory &history)
{
    history.setBufferSeconds(SensorHistory::kWholeSession);
    const ronny::Event odometry = decoded(odometryFrame(25, 0));
    for (int tick = 0; tick < 30 * 60 * 10; ++tick) {
        const double t = tick * 0.1;
        if (tick % 2 == 0) {
            const uint16_t mm[RONNY_IR_COUNT] = {static_cast<uint16_t>(80 + tick % 200), static_cast<uint16_t>(120 + tick % 150),
                                                 static_cast<uint16_t>(tick % 97 == 0 ? 0 : 200), 65535,
                                                 static_cast<uint16_t>(150 + (tick * 7) % 700)};
            history.add(t, decoded(relayFrame(mm)));
        }
        history.add(t + 0.05, odometry);
    }
}

double redrawMs(SensorPlot &plot, QImage &image)
{
    QElapsedTimer clock;
    clock.start();
    image.fill(Qt::white);
    plot.render(&image);
    return static_cast<double>(clock.nsecsElapsed()) / 1e6;
}
} // namespace

void benchSensorPlot(int frames)
{
    SensorHistory history;
    fillThirtyMinutes(history);
    SensorPlot plot(history);
    plot.resize(1000, 300);
    QImage image(plot.size(), QImage::Format_ARGB32_Premultiplied);
    const struct {
        const char *what;
        TimeRange range;
    } views[] = {{"whole 30-minute session", {0, history.lastTime()}},
                 {"last 30 s (following)", {history.lastTime() - 30, history.lastTime()}}};
    for (const auto &view : views) {
        plot.setFrozenRange(view.range);
        std::vector<double> times;
        for (int i = 0; i < frames; ++i) {
            times.push_back(redrawMs(plot, image));
        }
        std::sort(times.begin(), times.end());
        std::printf("sensor plot redraw, %-24s p50 %6.3f ms  max %6.3f ms   (goal: < 5 ms)\n", view.what,
                    times[times.size() / 2], times.back());
    }
}

} // namespace ronny::test
