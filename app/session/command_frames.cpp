#include "session/command_frames.hpp"

#include <QCoreApplication>

#include "protocol/ronny_protocol.h"

namespace ronny::session {

namespace {
// Wraps a ronny_pack_* call: the frame it writes into a buffer of the longest
// frame's size.
template <typename Pack> QByteArray frameOf(Pack pack)
{
    uint8_t buffer[RONNY_MAX_FRAME];
    const size_t length = pack(buffer, sizeof buffer);
    return QByteArray(reinterpret_cast<const char *>(buffer), static_cast<qsizetype>(length));
}
} // namespace

QString driveCommandName(DriveCommand command)
{
    switch (command) {
    case DriveCommand::Forward: return QCoreApplication::translate("DriveCommand", "forward");
    case DriveCommand::Backward: return QCoreApplication::translate("DriveCommand", "backward");
    case DriveCommand::RotateLeft: return QCoreApplication::translate("DriveCommand", "rotate left");
    case DriveCommand::RotateRight: return QCoreApplication::translate("DriveCommand", "rotate right");
    case DriveCommand::ForwardLeft: return QCoreApplication::translate("DriveCommand", "forward left");
    case DriveCommand::ForwardRight: return QCoreApplication::translate("DriveCommand", "forward right");
    }
    return QStringLiteral("?");
}

QByteArray driveFrame(DriveCommand command)
{
    switch (command) {
    case DriveCommand::Forward: return frameOf(ronny_pack_drive_forward);
    case DriveCommand::Backward: return frameOf(ronny_pack_drive_backward);
    case DriveCommand::RotateLeft: return frameOf(ronny_pack_turn_left);
    case DriveCommand::RotateRight: return frameOf(ronny_pack_turn_right);
    case DriveCommand::ForwardLeft: return frameOf(ronny_pack_drive_forward_left);
    case DriveCommand::ForwardRight: return frameOf(ronny_pack_drive_forward_right);
    }
    return QByteArray();
}

std::optional<QByteArray> stopFrame(ronny_dialect dialect)
{
    if (ronny_lookup(dialect, RONNY_HDR_STOP) != RONNY_MSG_STOP) {
        return std::nullopt;
    }
    return frameOf(ronny_pack_stop);
}

QByteArray setKpFrame(uint8_t gainByte)
{
    return frameOf([gainByte](uint8_t *buf, size_t cap) { return ronny_pack_set_kp(buf, cap, gainByte); });
}

QByteArray setKdFrame(uint8_t gainByte)
{
    return frameOf([gainByte](uint8_t *buf, size_t cap) { return ronny_pack_set_kd(buf, cap, gainByte); });
}

QByteArray setMotorTrimFrame(int8_t trim)
{
    return frameOf([trim](uint8_t *buf, size_t cap) { return ronny_pack_set_motor_trim(buf, cap, trim); });
}

QByteArray calibrateTapeSensorFrame() { return frameOf(ronny_pack_calibrate_tape_sensor); }

QByteArray requestRegulatorSettingsFrame() { return frameOf(ronny_pack_request_regulator_settings); }

QByteArray requestMissionPhaseFrame() { return frameOf(ronny_pack_request_mission_phase); }

QByteArray robotStateRequestFrames() { return requestRegulatorSettingsFrame() + requestMissionPhaseFrame(); }

std::optional<uint8_t> gainByte(int gain)
{
    if (gain < 0 || gain > kMaxGain || gain % kGainStep != 0) {
        return std::nullopt;
    }
    return static_cast<uint8_t>(gain / kGainStep);
}

} // namespace ronny::session
