// A recording output interface for the control core: every bus frame, motor
// output, claw position and LED state the core produces, in order.
#ifndef RONNY_TEST_CONTROL_IO_HPP
#define RONNY_TEST_CONTROL_IO_HPP

#include <cstdint>
#include <string>
#include <vector>

#include "core/control/control_unit.h"
#include "protocol/ronny_protocol.h"

namespace control_test {

struct SentFrame {
    uint8_t address;
    std::vector<uint8_t> bytes;
};

struct MotorOutput {
    uint8_t leftPwm;
    uint8_t leftDirection;
    uint8_t rightPwm;
    uint8_t rightDirection;
};

class RecordingIo {
public:
    RecordingIo();

    const control_io &io() const { return io_; }

    std::vector<SentFrame> frames;
    std::vector<MotorOutput> motors;
    std::vector<uint16_t> claw;
    std::vector<uint8_t> leds;
    bool refuseFrames = false;

    // Frames with one header, in order.
    std::vector<SentFrame> framesWith(uint8_t header) const;

private:
    control_io io_;
};

// A complete unit with its recorder; init done.
struct Fixture {
    RecordingIo rec;
    control_unit unit;
    uint32_t now = 0;

    Fixture();

    void frame(const uint8_t *bytes, size_t length);
    void sensors(uint16_t leftRear, uint16_t leftFront, uint16_t rightFront, uint16_t rightRear,
                 uint16_t front);
    void odometry(int8_t distanceMm, int8_t rotationDeg);
    void tape();
    void command(uint8_t header);
    void byteCommand(uint8_t header, uint8_t value);
    // n ticks of 2 ms
    void ticks(unsigned n);
};

// Distances of a robot centred in a corridor.
constexpr uint16_t kWallMm = 140;
constexpr uint16_t kOpen = RONNY_IR_ABOVE_RANGE;
constexpr uint16_t kFrontWallAtCentre = 230;

// Builds a map from rows of text around the start square: '#' wall,
// '.' drivable (visited), '?' unmapped. Row r, column c of the text is map
// square (x0 + r, y0 + c).
void drawMap(control_map &map, const std::vector<std::string> &rows, uint8_t x0, uint8_t y0);

std::string routeText(const control_route &route); // "NNEE..."

} // namespace control_test

#endif
