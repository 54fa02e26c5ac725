// Robot -> PC frames for tests, packed by the protocol library.
#ifndef RONNY_TESTS_SUPPORT_ROBOT_FRAMES_HPP
#define RONNY_TESTS_SUPPORT_ROBOT_FRAMES_HPP

#include <QByteArray>
#include <cstdint>

#include "protocol/ronny_protocol.h"

namespace ronny::test {

QByteArray positionFrame(int x, int y);
QByteArray squareFrame(int x, int y);
QByteArray wallFrame(int x, int y);
QByteArray goalFrame(int x, int y);
QByteArray autonomousFrame();
QByteArray manualFrame();
QByteArray relayFrame(const uint16_t (&mm)[RONNY_IR_COUNT]);
QByteArray odometryFrame(int distanceMm, int rotationDeg);

} // namespace ronny::test

#endif
