#include "tests/support/sample_session.hpp"

#include <algorithm>
#include <array>

#include "protocol/ronny_protocol.h"
#include "recording/wall_clock.hpp"

namespace ronny::recording::sample {
namespace {

constexpr uint64_t kMs = 1000;
constexpr uint64_t kSessionEndUs = 20000 * kMs;
constexpr uint64_t kAutonomousFromUs = 4000 * kMs;

// One message as the link carries it.
struct Frame {
    Direction direction;
    uint64_t timeUs;
    std::vector<uint8_t> bytes;
};

template <typename Pack> std::vector<uint8_t> packed(Pack pack)
{
    std::array<uint8_t, RONNY_MAX_FRAME> buffer{};
    const size_t length = pack(buffer.data(), buffer.size());
    return std::vector<uint8_t>(buffer.begin(), buffer.begin() + static_cast<long>(length));
}

void add(std::vector<Frame> &frames, Direction direction, uint64_t timeUs, std::vector<uint8_t> bytes)
{
    frames.push_back(Frame{direction, timeUs, std::move(bytes)});
}

// A wall-following run: the left wall wavers around 150 mm, the right side
// opens up (above range) every few seconds, the front closes in and then
// drops below range.
std::array<uint16_t, RONNY_IR_COUNT> distancesAt(unsigned step)
{
    const uint16_t wobble = static_cast<uint16_t>((step * 7) % 23);
    const uint16_t front = step < 60 ? static_cast<uint16_t>(880 - step * 12) : RONNY_IR_BELOW_RANGE;
    const bool rightOpen = (step / 12) % 2 == 1;
    return {static_cast<uint16_t>(140 + wobble), static_cast<uint16_t>(150 + wobble / 2),
            rightOpen ? static_cast<uint16_t>(RONNY_IR_ABOVE_RANGE) : static_cast<uint16_t>(210 - wobble),
            rightOpen ? static_cast<uint16_t>(RONNY_IR_ABOVE_RANGE) : static_cast<uint16_t>(205 - wobble),
            front};
}

void addSensorRelays(std::vector<Frame> &frames)
{
    unsigned step = 0;
    for (uint64_t t = 200 * kMs; t < kSessionEndUs; t += 200 * kMs, ++step) {
        const auto mm = distancesAt(step);
        add(frames, Direction::Received, t,
            packed([&](uint8_t *b, size_t cap) { return ronny_pack_sensor_relay(b, cap, mm.data()); }));
    }
}

void addOdometry(std::vector<Frame> &frames)
{
    // Moving from 1 s on; a turn (rotation, no distance) now and then.
    unsigned step = 0;
    for (uint64_t t = 1000 * kMs + 30 * kMs; t < kSessionEndUs; t += 100 * kMs, ++step) {
        const bool turning = step % 25 >= 22;
        const int8_t distance = turning ? 0 : static_cast<int8_t>(9 + step % 3);
        const int8_t rotation = turning ? static_cast<int8_t>(-30) : 0;
        add(frames, Direction::Received, t, packed([&](uint8_t *b, size_t cap) {
                return ronny_pack_odometry(b, cap, distance, rotation);
            }));
    }
}

void addManualDriving(std::vector<Frame> &frames)
{
    add(frames, Direction::Received, 50 * kMs,
        packed([](uint8_t *b, size_t cap) { return ronny_pack_manual_mode(b, cap); }));
    for (uint64_t t = 1000 * kMs; t < 2500 * kMs; t += 50 * kMs)
        add(frames, Direction::Sent, t,
            packed([](uint8_t *b, size_t cap) { return ronny_pack_drive_forward(b, cap); }));
    for (uint64_t t = 2500 * kMs; t < 3000 * kMs; t += 50 * kMs)
        add(frames, Direction::Sent, t,
            packed([](uint8_t *b, size_t cap) { return ronny_pack_turn_left(b, cap); }));
    add(frames, Direction::Sent, 3100 * kMs,
        packed([](uint8_t *b, size_t cap) { return ronny_pack_set_kp(b, cap, 100); }));
    add(frames, Direction::Sent, 3300 * kMs,
        packed([](uint8_t *b, size_t cap) { return ronny_pack_set_kd(b, cap, 145); }));
    add(frames, Direction::Sent, 3500 * kMs,
        packed([](uint8_t *b, size_t cap) { return ronny_pack_set_motor_trim(b, cap, -3); }));
}

void addExploration(std::vector<Frame> &frames)
{
    add(frames, Direction::Received, kAutonomousFromUs,
        packed([](uint8_t *b, size_t cap) { return ronny_pack_autonomous_mode(b, cap); }));
    // Up the corridor from the start square (16, 16) to (16, 28).
    uint8_t y = 16;
    for (uint64_t t = kAutonomousFromUs + 500 * kMs; t < 17000 * kMs && y <= 28; t += 1000 * kMs, ++y) {
        add(frames, Direction::Received, t,
            packed([&](uint8_t *b, size_t cap) { return ronny_pack_position(b, cap, 16, y); }));
        add(frames, Direction::Received, t + 20 * kMs,
            packed([&](uint8_t *b, size_t cap) { return ronny_pack_mapped_square(b, cap, 16, y); }));
        add(frames, Direction::Received, t + 40 * kMs,
            packed([&](uint8_t *b, size_t cap) { return ronny_pack_mapped_wall(b, cap, 15, y); }));
    }
    add(frames, Direction::Received, 15000 * kMs + 70 * kMs,
        packed([](uint8_t *b, size_t cap) { return ronny_pack_tape_found(b, cap); }));
    add(frames, Direction::Received, 16000 * kMs + 70 * kMs,
        packed([](uint8_t *b, size_t cap) { return ronny_pack_mapped_goal(b, cap, 16, 28); }));
    add(frames, Direction::Sent, 18000 * kMs,
        packed([](uint8_t *b, size_t cap) { return ronny_pack_calibrate_tape_sensor(b, cap); }));
    add(frames, Direction::Received, 18000 * kMs + 150 * kMs,
        packed([](uint8_t *b, size_t cap) { return ronny_pack_tape_reference(b, cap, 87); }));
}

// Serial ports deliver what has arrived: every ninth frame is split over two
// chunks 1 ms apart, and a frame due within 2 ms of the previous received one
// shares its chunk.
std::vector<Chunk> chunked(const std::vector<Frame> &frames)
{
    std::vector<Chunk> chunks;
    unsigned received = 0;
    for (const Frame &frame : frames) {
        Chunk *last = chunks.empty() ? nullptr : &chunks.back();
        const bool isReceived = frame.direction == Direction::Received;
        if (isReceived && ++received % 9 == 0 && frame.bytes.size() > 1) {
            const auto middle = frame.bytes.begin() + static_cast<long>(frame.bytes.size() / 2);
            chunks.push_back(Chunk{frame.direction, frame.timeUs, {frame.bytes.begin(), middle}});
            chunks.push_back(Chunk{frame.direction, frame.timeUs + kMs, {middle, frame.bytes.end()}});
        } else if (last && isReceived && last->direction == Direction::Received &&
                   frame.timeUs - last->timeUs <= 2 * kMs) {
            last->bytes.insert(last->bytes.end(), frame.bytes.begin(), frame.bytes.end());
        } else {
            chunks.push_back(Chunk{frame.direction, frame.timeUs, frame.bytes});
        }
    }
    return chunks;
}

} // namespace

std::vector<Chunk> sessionChunks()
{
    std::vector<Frame> frames;
    addManualDriving(frames);
    addSensorRelays(frames);
    addOdometry(frames);
    addExploration(frames);
    std::stable_sort(frames.begin(), frames.end(),
                     [](const Frame &a, const Frame &b) { return a.timeUs < b.timeUs; });
    return chunked(frames);
}

SessionHeader sessionHeader()
{
    SessionHeader header;
    header.startUnixUs = *parseUtc("2025-05-17T09:30:00.000000Z");
    header.link = "serial";
    header.linkSettings = {{"port", "/dev/rfcomm0"}, {"baud", "115200"}, {"dialect", "standard"}};
    return header;
}

} // namespace ronny::recording::sample
