// Sensor messages added to a sensor history at chosen times, for the tests
// of the history and its plot.
#ifndef RONNY_TESTS_SUPPORT_SENSOR_SAMPLES_HPP
#define RONNY_TESTS_SUPPORT_SENSOR_SAMPLES_HPP

#include <QByteArray>
#include <cstdint>

#include "model/sensor_history.hpp"
#include "protocol/ronny_message.hpp"

namespace ronny::test {

// The one event a frame decodes to.
ronny::Event decodeOne(const QByteArray &frame);
void addRelay(model::SensorHistory &history, double seconds, uint16_t a, uint16_t b, uint16_t c, uint16_t d,
              uint16_t e);
void addOdometry(model::SensorHistory &history, double seconds, int mm);
// A relay every 0.2 s and an odometry message 0.1 s after each, from `from`
// to `to` seconds.
void fillSeconds(model::SensorHistory &history, double from, double to);

} // namespace ronny::test

#endif
