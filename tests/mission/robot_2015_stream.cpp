#include "tests/mission/robot_2015_stream.hpp"

#include <cstdlib>

#include "recording/timed_decoder.hpp"

namespace ronny::mission::test {

namespace {

// The 2015 messages for one standard one, appended to bytes.
void translate(const ronny::Message &message, int &odometrySum, std::vector<uint8_t> &bytes)
{
    const auto append = [&bytes](const ronny::Message &out) {
        const std::vector<uint8_t> frame = ronny::encode(out);
        bytes.insert(bytes.end(), frame.begin(), frame.end());
    };
    switch (ronny::idOf(message)) {
    case RONNY_MSG_SENSOR_RELAY: {
        ronny::Msg<RONNY_MSG_SENSOR_READINGS> readings;
        readings.mm = ronny::as<RONNY_MSG_SENSOR_RELAY>(message).mm;
        append(readings);
        break;
    }
    case RONNY_MSG_ODOMETRY:
        odometrySum += ronny::as<RONNY_MSG_ODOMETRY>(message).distance_mm;
        while (std::abs(odometrySum) >= 100) {
            ronny::Msg<RONNY_MSG_ODOMETRY_2015> summed;
            summed.distance_mm = odometrySum > 0 ? 100 : -100;
            odometrySum -= summed.distance_mm;
            append(summed);
        }
        break;
    case RONNY_MSG_REGULATOR_SETTINGS:
    case RONNY_MSG_MISSION_PHASE:
    case RONNY_MSG_BUS_HEALTH:
    case RONNY_MSG_TAPE_FOUND:
        break;
    default:
        append(message);
        break;
    }
}

} // namespace

std::vector<recording::TimedEvent> as2015Robot(const std::vector<recording::TimedEvent> &standard)
{
    recording::TimedDecoder decoder(RONNY_DIALECT_2015);
    std::vector<recording::TimedEvent> out;
    int odometrySum = 0;
    for (std::size_t i = 0; i < standard.size();) {
        // One record per time, as the link delivered them.
        recording::Record record;
        record.timeUs = standard[i].timeUs;
        for (; i < standard.size() && standard[i].timeUs == record.timeUs; ++i) {
            const recording::TimedEvent &timed = standard[i];
            if (timed.direction == recording::Direction::Received && !timed.event.isError)
                translate(timed.event.message, odometrySum, record.bytes);
        }
        if (!record.bytes.empty())
            decoder.feed(record, out);
    }
    decoder.finish(out);
    return out;
}

std::vector<recording::TimedEvent> withoutPhaseReports(const std::vector<recording::TimedEvent> &standard)
{
    std::vector<recording::TimedEvent> out;
    for (const recording::TimedEvent &timed : standard)
        if (timed.event.isError || ronny::idOf(timed.event.message) != RONNY_MSG_MISSION_PHASE)
            out.push_back(timed);
    return out;
}

} // namespace ronny::mission::test
