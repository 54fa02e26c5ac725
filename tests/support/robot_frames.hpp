// Frames for tests, packed by the protocol library (robot -> PC ones by
// name; any other with packedFrame).
#ifndef RONNY_TESTS_SUPPORT_ROBOT_FRAMES_HPP
#define RONNY_TESTS_SUPPORT_ROBOT_FRAMES_HPP

#include <QByteArray>
#include <cstdint>

#include "protocol/ronny_protocol.h"

namespace ronny::test {

// The frame a ronny_pack_* call (or a lambda around one) writes.
template <typename Pack> QByteArray packedFrame(Pack pack)
{
    uint8_t buffer[RONNY_MAX_FRAME];
    const size_t length = pack(buffer, sizeof buffer);
    return QByteArray(reinterpret_cast<const char *>(buffer), static_cast<qsizetype>(length));
}

QByteArray positionFrame(int x, int y);
QByteArray squareFrame(int x, int y);
QByteArray wallFrame(int x, int y);
QByteArray goalFrame(int x, int y);
QByteArray autonomousFrame();
QByteArray manualFrame();
QByteArray relayFrame(const uint16_t (&mm)[RONNY_IR_COUNT]);
QByteArray odometryFrame(int distanceMm, int rotationDeg);
// 0x36: the regulator settings the robot runs (gain bytes in units of 32).
QByteArray regulatorSettingsFrame(uint8_t kpByte, uint8_t kdByte, int8_t trim);

} // namespace ronny::test

#endif
