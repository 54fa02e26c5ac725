// A robot profile's true values as the calibration a station writes to the
// robot (0xCD to the control unit, 0xD2 to the sensor unit), and what the
// robot's read-backs (0x39, 0x71) say it holds: the calibrated missions of
// tests/firmware/sim and tests/firmware/emu, and any test that plays the
// person bringing a robot up.
#ifndef RONNY_TESTS_SUPPORT_ROBOT_CALIBRATION_HPP
#define RONNY_TESTS_SUPPORT_ROBOT_CALIBRATION_HPP

#include <cstdint>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "sim/robot_profile.hpp"

extern "C" {
#include "protocol/ronny_protocol.h"
}

namespace ronny::test {

struct CalibrationWrite {
    uint8_t unit;  // RONNY_MODULE_CONTROL or RONNY_MODULE_SENSOR
    uint8_t field; // RONNY_CONTROL_CAL_* or RONNY_SENSOR_CAL_*
    int16_t value;
};

// A profile file (resources/robots/NAME.txt); std::runtime_error with the
// file's first problem when it does not read.
sim::RobotProfile loadRobotProfile(const std::string &path);

// The fields a profile gives (docs/robot-profiles.md): the turn per tick
// and travel per tick, the harness's three facts. The IR spread is left
// to the bring-up's wall readings (a profile's spread is in millimetres on
// the curve, the calibration's in ADC counts).
std::vector<CalibrationWrite> trueCalibration(const sim::RobotProfile &robot);

// The writes as the PC's bytes, packed by the protocol library.
std::vector<uint8_t> calibrationFrames(const std::vector<CalibrationWrite> &writes);

// The read-backs in bytes the PC received: the last of each unit's field.
class CalibrationReadBacks {
public:
    CalibrationReadBacks();
    // The PC's bytes in order (a frame may be split between calls).
    void feed(const std::vector<uint8_t> &pcBytes);
    // Empty when every write was answered ok with its value; else the
    // first that was not, named.
    std::string unconfirmed(const std::vector<CalibrationWrite> &writes) const;
    // Whether a read-back of the write's field came (whatever it said).
    bool answered(const CalibrationWrite &write) const;

private:
    struct ReadBack {
        uint8_t status;
        int16_t value;
    };
    static void take(void *context, const ronny_event *event);
    ronny_decoder decoder_{};
    std::map<std::pair<uint8_t, uint8_t>, ReadBack> last_;
};

// The writes one at a time, as a station sends them: the next once the
// robot read the last one back (a unit busy programming its EEPROM takes
// no more than a frame or two meanwhile).
class PacedCalibration {
public:
    explicit PacedCalibration(std::vector<CalibrationWrite> writes) : writes_(std::move(writes)) {}
    // Takes what the PC received since the last call; returns the bytes to
    // send now (empty while the last write waits for its read-back).
    std::vector<uint8_t> step(const std::vector<uint8_t> &pcBytes);
    bool done() const { return next_ == writes_.size() && (next_ == 0 || readBacks_.answered(writes_.back())); }
    const CalibrationReadBacks &readBacks() const { return readBacks_; }

private:
    std::vector<CalibrationWrite> writes_;
    size_t next_ = 0;
    CalibrationReadBacks readBacks_;
};

} // namespace ronny::test

#endif
