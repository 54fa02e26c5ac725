// The frames the station sends to the robot, encoded with the protocol
// library, and the scale of the regulator gains.
//
// Only one data byte carries KP or KD, so the byte is the gain in steps of
// 32: byte 100 = gain 3200 and byte 145 = gain 4640, the 2015 firmware's
// defaults (2015 system section 2.2).
#ifndef RONNY_SESSION_COMMAND_FRAMES_HPP
#define RONNY_SESSION_COMMAND_FRAMES_HPP

#include <QByteArray>
#include <QString>
#include <cstdint>
#include <optional>

#include "protocol/ronny_protocol.h"

namespace ronny::session {

enum class DriveCommand { Forward, Backward, RotateLeft, RotateRight, ForwardLeft, ForwardRight };

// "forward", "backward", "rotate left", ...
QString driveCommandName(DriveCommand command);

QByteArray driveFrame(DriveCommand command);
// The stop the robot of `dialect` understands: 0xCB for this system's
// firmware; nothing for the 2015 firmware, which stops when the drive
// commands stop.
std::optional<QByteArray> stopFrame(ronny_dialect dialect);
QByteArray setKpFrame(uint8_t gainByte);
QByteArray setKdFrame(uint8_t gainByte);
QByteArray setMotorTrimFrame(int8_t trim);
QByteArray calibrateTapeSensorFrame();
// Asks the control unit for a 0x36 report of its regulator settings.
QByteArray requestRegulatorSettingsFrame();
// Asks the control unit for a 0x37 report of its mission phase.
QByteArray requestMissionPhaseFrame();
// What the station asks a standard-dialect robot when a link opens: its
// regulator settings, then its mission phase.
QByteArray robotStateRequestFrames();

constexpr int kGainStep = RONNY_GAIN_UNIT;
constexpr int kMaxGainByte = 255;
constexpr int kMaxGain = kMaxGainByte * kGainStep; // 8160
constexpr int kDefaultKp = 3200;
constexpr int kDefaultKd = 4640;
constexpr int kMinMotorTrim = -128;
constexpr int kMaxMotorTrim = 127;

// The byte that carries `gain`, or nothing when the gain cannot be sent
// (negative, above 8160 or not a multiple of 32).
std::optional<uint8_t> gainByte(int gain);

} // namespace ronny::session

#endif
