#include "tests/support/sensor_samples.hpp"

#include <gtest/gtest.h>

#include "tests/support/robot_frames.hpp"
#include "tests/support/timed_events.hpp"

namespace ronny::test {

ronny::Event decodeOne(const QByteArray &frame)
{
    const std::vector<ronny::Event> events = decodedEvents(frame);
    EXPECT_EQ(events.size(), 1u);
    return events.front();
}

void addRelay(model::SensorHistory &history, double seconds, uint16_t a, uint16_t b, uint16_t c, uint16_t d, uint16_t e)
{
    const uint16_t mm[RONNY_IR_COUNT] = {a, b, c, d, e};
    history.add(seconds, decodeOne(relayFrame(mm)));
}

void addOdometry(model::SensorHistory &history, double seconds, int mm)
{
    history.add(seconds, decodeOne(odometryFrame(mm, 0)));
}

void fillSeconds(model::SensorHistory &history, double from, double to)
{
    for (int step = 0; from + step * 0.2 <= to + 1e-9; ++step) {
        const double t = from + step * 0.2;
        const auto value = static_cast<uint16_t>(100 + static_cast<int>(t * 10) % 150);
        addRelay(history, t, value, value, value, value, static_cast<uint16_t>(value + 200));
        addOdometry(history, t + 0.1, 10);
    }
}

} // namespace ronny::test
