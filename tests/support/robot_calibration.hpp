// A robot profile's true values as the calibration a station writes to the
// robot (0xCD to the control unit, 0xD2 to the sensor unit), written one at
// a time and read back by the station's own sequence (app/bringup): the
// calibrated missions of tests/firmware/sim and tests/firmware/emu, and any
// test that plays the person bringing a robot up.
#ifndef RONNY_TESTS_SUPPORT_ROBOT_CALIBRATION_HPP
#define RONNY_TESTS_SUPPORT_ROBOT_CALIBRATION_HPP

#include <cstdint>
#include <string>
#include <vector>

#include "bringup/calibration_transfer.hpp"
#include "protocol/ronny_message.hpp"
#include "sim/robot_profile.hpp"

namespace ronny::test {

// A profile file (resources/robots/NAME.txt); std::runtime_error with the
// file's first problem when it does not read.
sim::RobotProfile loadRobotProfile(const std::string &path);

// The fields a profile gives (docs/robot-profiles.md): the turn per tick
// and travel per tick, the harness's three facts. The IR spread is left
// to the bring-up's wall readings (a profile's spread is in millimetres on
// the curve, the calibration's in ADC counts).
bringup::CalibrationSet trueCalibration(const sim::RobotProfile &robot);

// The station's paced write and read-back (bringup::CalibrationWrite),
// driven by a test's loop over the PC's bytes: the next write once the
// robot read the last one back (a unit busy programming its EEPROM takes
// no more than a frame or two meanwhile).
class PacedCalibration {
public:
    explicit PacedCalibration(const bringup::CalibrationSet &wanted) : write_(wanted) {}
    // Takes what the PC received since the last call; returns the bytes to
    // send now (empty while the last write waits for its read-back).
    std::vector<uint8_t> step(const std::vector<uint8_t> &pcBytes);
    bool done() const { return write_.finished(); }
    // Empty when every write was read back ok with its value; else the
    // first that was not, described, or what is still unwritten.
    std::string unconfirmed() const;

private:
    bringup::CalibrationWrite write_;
    ronny::Decoder decoder_;
};

} // namespace ronny::test

#endif
