// Sessions written out by hand for the mission tests: what the robot sends,
// message by message, at the session times the test gives.
#ifndef RONNY_TESTS_MISSION_EVENT_SCRIPT_HPP
#define RONNY_TESTS_MISSION_EVENT_SCRIPT_HPP

#include <cstdint>
#include <vector>

#include "mission/phase.hpp"
#include "recording/timed_event.hpp"

namespace ronny::mission::test {

class EventScript {
public:
    // The time of the messages that follow, in seconds of session time.
    EventScript &at(double seconds);
    EventScript &autonomous();
    EventScript &manual();
    EventScript &position(int x, int y);
    EventScript &explored(int x, int y);
    EventScript &wall(int x, int y);
    EventScript &goal(int x, int y);
    EventScript &tape();
    EventScript &odometry(int distanceMm);     // standard: with rotation 0
    EventScript &odometry2015(int distanceMm); // one data byte
    EventScript &phase(Phase phase, int x, int y);
    EventScript &regulator(int kp, int kd, int trim);
    EventScript &implausibleReadings(int sensors); // 0x38: bit i for IR sensor i
    // 0x39 (control) or 0x71 (sensor) read-back.
    EventScript &calibration(bool controlUnit, ronny_calibration_status status, int field, int value);
    EventScript &decoderError();

    const std::vector<recording::TimedEvent> &events() const { return events_; }

private:
    EventScript &add(const ronny::Message &message);
    uint64_t nowUs_ = 0;
    std::vector<recording::TimedEvent> events_;
};

uint64_t us(double seconds);

} // namespace ronny::mission::test

#endif
