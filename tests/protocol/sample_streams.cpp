#include "tests/protocol/sample_streams.hpp"

#include "tests/protocol/golden_vectors.h"

namespace ronny::test {

namespace {

// Appends a frame packed by one of the ronny_pack_* functions.
template <typename Pack> void append(Bytes &stream, Pack pack)
{
    uint8_t frame[RONNY_MAX_FRAME];
    const size_t length = pack(frame, sizeof frame);
    stream.insert(stream.end(), frame, frame + length);
}

void appendOdometry(Bytes &stream, ronny_dialect dialect, int8_t distance, int8_t rotation)
{
    if (dialect == RONNY_DIALECT_2015)
        append(stream, [&](uint8_t *b, size_t c) { return ronny_pack_odometry_2015(b, c, distance); });
    else
        append(stream,
               [&](uint8_t *b, size_t c) { return ronny_pack_odometry(b, c, distance, rotation); });
}

} // namespace

Bytes goldenStream(ronny_dialect dialect)
{
    const unsigned mask = dialect == RONNY_DIALECT_2015 ? GOLDEN_IN_2015 : GOLDEN_IN_STANDARD;
    Bytes stream;
    for (size_t i = 0; i < golden_vector_count; ++i)
        if (golden_vectors[i].dialects & mask)
            stream.insert(stream.end(), golden_vectors[i].bytes,
                          golden_vectors[i].bytes + golden_vectors[i].length);
    return stream;
}

Bytes mixedStream(ronny_dialect dialect)
{
    Bytes stream;
    append(stream, [](uint8_t *b, size_t c) { return ronny_pack_autonomous_mode(b, c); });
    for (uint8_t step = 0; step < 6; ++step) {
        const uint16_t mm[RONNY_IR_COUNT] = {uint16_t(140 + step), 151, uint16_t(300 - step), 0,
                                             uint16_t(65535 - step)};
        append(stream, [&](uint8_t *b, size_t c) { return ronny_pack_sensor_relay(b, c, mm); });
        appendOdometry(stream, dialect, int8_t(5 + step), int8_t(-2 * step));
        append(stream, [&](uint8_t *b, size_t c) {
            return ronny_pack_position(b, c, uint8_t(16 - step), 16);
        });
        append(stream, [&](uint8_t *b, size_t c) {
            return ronny_pack_mapped_square(b, c, uint8_t(16 - step), 16);
        });
        append(stream, [&](uint8_t *b, size_t c) {
            return ronny_pack_mapped_wall(b, c, uint8_t(16 - step), 15);
        });
        if (step == 2) {
            // Corruption: a byte that is no header, then a position frame
            // whose x byte (0x34 = 52) is out of range and is itself a header.
            stream.push_back(0x00);
            stream.push_back(RONNY_HDR_POSITION);
            stream.push_back(RONNY_HDR_MAPPED_WALL);
            stream.push_back(3);
            stream.push_back(4);
        }
    }
    append(stream, [](uint8_t *b, size_t c) { return ronny_pack_tape_found(b, c); });
    append(stream, [](uint8_t *b, size_t c) { return ronny_pack_mapped_goal(b, c, 10, 16); });
    append(stream, [](uint8_t *b, size_t c) { return ronny_pack_manual_mode(b, c); });
    // A sensor relay cut off after its first distance.
    const uint16_t mm[RONNY_IR_COUNT] = {200, 201, 202, 203, 204};
    Bytes last;
    append(last, [&](uint8_t *b, size_t c) { return ronny_pack_sensor_relay(b, c, mm); });
    stream.insert(stream.end(), last.begin(), last.begin() + 3);
    return stream;
}

} // namespace ronny::test
