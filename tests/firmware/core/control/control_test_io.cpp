#include "tests/firmware/core/control/control_test_io.hpp"

namespace control_test {

namespace {

RecordingIo &self(void *context)
{
    return *static_cast<RecordingIo *>(context);
}

int busSend(void *context, uint8_t address, const uint8_t *frame, uint8_t length)
{
    RecordingIo &rec = self(context);
    if (rec.refuseFrames) {
        return 0;
    }
    rec.frames.push_back({address, std::vector<uint8_t>(frame, frame + length)});
    return 1;
}

void setMotors(void *context, uint8_t leftPwm, uint8_t leftDirection, uint8_t rightPwm,
               uint8_t rightDirection)
{
    self(context).motors.push_back({leftPwm, leftDirection, rightPwm, rightDirection});
}

void setClaw(void *context, uint16_t pulse)
{
    self(context).claw.push_back(pulse);
}

void setLeds(void *context, uint8_t leds)
{
    self(context).leds.push_back(leds);
}

} // namespace

RecordingIo::RecordingIo() : io_{busSend, setMotors, setClaw, setLeds} {}

std::vector<SentFrame> RecordingIo::framesWith(uint8_t header) const
{
    std::vector<SentFrame> out;
    for (const SentFrame &f : frames) {
        if (!f.bytes.empty() && f.bytes[0] == header) {
            out.push_back(f);
        }
    }
    return out;
}

Fixture::Fixture()
{
    control_init(&unit, &rec.io(), &rec);
}

void Fixture::frame(const uint8_t *bytes, size_t length)
{
    control_bus_frame(&unit, bytes, static_cast<uint8_t>(length), now);
}

void Fixture::sensors(uint16_t leftRear, uint16_t leftFront, uint16_t rightFront,
                      uint16_t rightRear, uint16_t front)
{
    const uint16_t mm[RONNY_IR_COUNT] = {leftRear, leftFront, rightFront, rightRear, front};
    uint8_t buf[RONNY_MAX_FRAME];
    size_t n = ronny_pack_sensor_readings(buf, sizeof buf, mm);
    frame(buf, n);
}

void Fixture::odometry(int8_t distanceMm, int8_t rotationDeg)
{
    uint8_t buf[RONNY_MAX_FRAME];
    size_t n = ronny_pack_odometry(buf, sizeof buf, distanceMm, rotationDeg);
    frame(buf, n);
}

void Fixture::tape()
{
    uint8_t buf[RONNY_MAX_FRAME];
    size_t n = ronny_pack_tape_found(buf, sizeof buf);
    frame(buf, n);
}

void Fixture::command(uint8_t header)
{
    frame(&header, 1);
}

void Fixture::byteCommand(uint8_t header, uint8_t value)
{
    const uint8_t bytes[2] = {header, value};
    frame(bytes, 2);
}

void Fixture::ticks(unsigned n)
{
    for (unsigned i = 0; i < n; ++i) {
        now += 2;
        control_tick(&unit, now);
    }
}

void drawMap(control_map &map, const std::vector<std::string> &rows, uint8_t x0, uint8_t y0)
{
    for (size_t r = 0; r < rows.size(); ++r) {
        for (size_t c = 0; c < rows[r].size(); ++c) {
            uint8_t cell = CONTROL_CELL_UNMAPPED;
            if (rows[r][c] == '#') {
                cell = CONTROL_CELL_WALL;
            } else if (rows[r][c] == '.') {
                cell = CONTROL_CELL_NOT_WALL;
            }
            map.cells[x0 + r][y0 + c] = cell;
        }
    }
}

std::string routeText(const control_route &route)
{
    static const char kLetters[] = "NESW";
    std::string text;
    for (uint8_t i = 0; i < route.length; ++i) {
        text += kLetters[control_route_step(&route, i)];
    }
    return text;
}

} // namespace control_test
