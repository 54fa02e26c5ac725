#include "tests/mission/event_script.hpp"

#include <cmath>

namespace ronny::mission::test {

uint64_t us(double seconds) { return static_cast<uint64_t>(std::llround(seconds * 1e6)); }

EventScript &EventScript::at(double seconds)
{
    nowUs_ = us(seconds);
    return *this;
}

EventScript &EventScript::add(const ronny::Message &message)
{
    recording::TimedEvent timed;
    timed.direction = recording::Direction::Received;
    timed.timeUs = nowUs_;
    timed.event.message = message;
    timed.event.header = ronny::headerOf(message);
    events_.push_back(std::move(timed));
    return *this;
}

namespace {
template <ronny_msg_id Id> ronny::Message square(int x, int y)
{
    ronny::Msg<Id> m;
    m.x = x;
    m.y = y;
    return m;
}
} // namespace

EventScript &EventScript::autonomous() { return add(ronny::Msg<RONNY_MSG_AUTONOMOUS_MODE>{}); }
EventScript &EventScript::manual() { return add(ronny::Msg<RONNY_MSG_MANUAL_MODE>{}); }
EventScript &EventScript::position(int x, int y) { return add(square<RONNY_MSG_POSITION>(x, y)); }
EventScript &EventScript::explored(int x, int y) { return add(square<RONNY_MSG_MAPPED_SQUARE>(x, y)); }
EventScript &EventScript::wall(int x, int y) { return add(square<RONNY_MSG_MAPPED_WALL>(x, y)); }
EventScript &EventScript::goal(int x, int y) { return add(square<RONNY_MSG_MAPPED_GOAL>(x, y)); }
EventScript &EventScript::tape() { return add(ronny::Msg<RONNY_MSG_TAPE_FOUND>{}); }

EventScript &EventScript::odometry(int distanceMm)
{
    ronny::Msg<RONNY_MSG_ODOMETRY> m;
    m.distance_mm = distanceMm;
    return add(m);
}

EventScript &EventScript::odometry2015(int distanceMm)
{
    ronny::Msg<RONNY_MSG_ODOMETRY_2015> m;
    m.distance_mm = distanceMm;
    return add(m);
}

EventScript &EventScript::phase(Phase phase, int x, int y)
{
    ronny::Msg<RONNY_MSG_MISSION_PHASE> m;
    m.phase = static_cast<int>(phase);
    m.x = x;
    m.y = y;
    return add(m);
}

EventScript &EventScript::implausibleReadings(int sensors)
{
    ronny::Msg<RONNY_MSG_IMPLAUSIBLE_READINGS> m;
    m.value = sensors;
    return add(m);
}

EventScript &EventScript::calibration(bool controlUnit, ronny_calibration_status status, int field, int value)
{
    ronny::CalibrationFields fields;
    fields.status = status;
    fields.version = status == RONNY_CALIBRATION_BLANK ? 255 : 1;
    fields.field = field;
    fields.value = value;
    if (controlUnit) {
        ronny::Msg<RONNY_MSG_CONTROL_CALIBRATION> m;
        static_cast<ronny::CalibrationFields &>(m) = fields;
        return add(m);
    }
    ronny::Msg<RONNY_MSG_SENSOR_CALIBRATION> m;
    static_cast<ronny::CalibrationFields &>(m) = fields;
    return add(m);
}

EventScript &EventScript::regulator(int kp, int kd, int trim)
{
    ronny::Msg<RONNY_MSG_REGULATOR_SETTINGS> m;
    m.kp = kp;
    m.kd = kd;
    m.trim = trim;
    return add(m);
}

EventScript &EventScript::decoderError()
{
    recording::TimedEvent timed;
    timed.timeUs = nowUs_;
    timed.event.isError = true;
    timed.event.error = RONNY_ERROR_UNKNOWN_HEADER;
    events_.push_back(std::move(timed));
    return *this;
}

} // namespace ronny::mission::test
