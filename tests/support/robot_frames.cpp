#include "tests/support/robot_frames.hpp"

namespace ronny::test {

namespace {
uint8_t u8(int v) { return static_cast<uint8_t>(v); }
} // namespace

QByteArray positionFrame(int x, int y)
{
    return packedFrame([=](uint8_t *b, size_t c) { return ronny_pack_position(b, c, u8(x), u8(y)); });
}
QByteArray squareFrame(int x, int y)
{
    return packedFrame([=](uint8_t *b, size_t c) { return ronny_pack_mapped_square(b, c, u8(x), u8(y)); });
}
QByteArray wallFrame(int x, int y)
{
    return packedFrame([=](uint8_t *b, size_t c) { return ronny_pack_mapped_wall(b, c, u8(x), u8(y)); });
}
QByteArray goalFrame(int x, int y)
{
    return packedFrame([=](uint8_t *b, size_t c) { return ronny_pack_mapped_goal(b, c, u8(x), u8(y)); });
}
QByteArray autonomousFrame() { return packedFrame(ronny_pack_autonomous_mode); }
QByteArray manualFrame() { return packedFrame(ronny_pack_manual_mode); }
QByteArray relayFrame(const uint16_t (&mm)[RONNY_IR_COUNT])
{
    return packedFrame([&](uint8_t *b, size_t c) { return ronny_pack_sensor_relay(b, c, mm); });
}
QByteArray odometryFrame(int distanceMm, int rotationDeg)
{
    return packedFrame([=](uint8_t *b, size_t c) {
        return ronny_pack_odometry(b, c, static_cast<int8_t>(distanceMm), static_cast<int8_t>(rotationDeg));
    });
}

QByteArray regulatorSettingsFrame(uint8_t kpByte, uint8_t kdByte, int8_t trim)
{
    return packedFrame([=](uint8_t *b, size_t c) { return ronny_pack_regulator_settings(b, c, kpByte, kdByte, trim); });
}

} // namespace ronny::test
