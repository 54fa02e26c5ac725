// The robot profile's wiring facts on the emulated chips' pins: the
// project's images, which assume the nominal (2015) harness, on robots wired
// otherwise. Each wrong assumption must show where it would on a real
// robot: in what the firmware reports, or in what the robot does.
#include <gtest/gtest.h>

#include <cmath>
#include <optional>

#include "tests/firmware/emu/emu_test_support.hpp"

extern "C" {
#include "protocol/ronny_protocol.h"
}

namespace ronny::emu::test {
namespace {

constexpr SimTime kWiringMs = sim::kMillisecond;

EmulatorOptions withRobot(const sim::RobotProfile &robot, SwitchPosition mode)
{
    EmulatorOptions options;
    options.world.irNoiseScale = 0.0;
    options.world.robot = robot;
    options.mode = mode;
    return options;
}

// The last sensor_relay (0xB0) the PC received: the sensor unit's five
// distances in 0x40 order, as the firmware names them.
class RelayReader {
public:
    RelayReader() { ronny_decoder_init(&decoder_, RONNY_DIALECT_STANDARD); }
    void feed(const std::vector<uint8_t> &bytes) { ronny_decoder_feed(&decoder_, bytes.data(), bytes.size(), &onEvent, this); }
    std::optional<std::array<uint16_t, RONNY_IR_COUNT>> last;

private:
    static void onEvent(void *context, const ronny_event *event)
    {
        if (event->kind != RONNY_EVENT_MESSAGE || event->message.id != RONNY_MSG_SENSOR_RELAY)
            return;
        auto &distances = static_cast<RelayReader *>(context)->last.emplace();
        std::copy(event->message.u.distances_mm, event->message.u.distances_mm + RONNY_IR_COUNT, distances.begin());
    }
    ronny_decoder decoder_{};
};

// The right front sensor of this robot reads 60 mm short, so the two right
// sensors tell apart: what the firmware reports as right front and right rear.
std::array<uint16_t, RONNY_IR_COUNT> reportedDistances(bool rightFrontOnAdc3)
{
    sim::RobotProfile robot;
    robot.rightFrontOnAdc3 = rightFrontOnAdc3;
    robot.irSpread[RONNY_IR_RIGHT_FRONT] = {-60.0, 1.0};
    EmulatedRobot emulated(loadTestMaze("01-straight.txt"), projectImages(), withRobot(robot, SwitchPosition::Manual));
    RelayReader relay;
    emulated.runUntil(800 * kWiringMs);
    relay.feed(emulated.pcRead());
    EXPECT_FALSE(emulated.crash());
    EXPECT_TRUE(relay.last) << "no sensor_relay in 0.8 s";
    return relay.last.value_or(std::array<uint16_t, RONNY_IR_COUNT>{});
}

// Turns left in manual mode (turn_left every 50 ms for a second): the true
// turn (degrees, + counter-clockwise as seen from above) and the rotation
// the firmware relayed to the PC over the same time.
struct LeftTurn {
    double trueDeg = 0.0;
    int reportedDeg = 0;
};

LeftTurn turnLeft(bool encodersCrossed)
{
    sim::RobotProfile robot;
    robot.encodersCrossed = encodersCrossed;
    EmulatedRobot emulated(loadTestMaze("01-straight.txt"), projectImages(), withRobot(robot, SwitchPosition::Manual));
    emulated.runUntil(300 * kWiringMs);
    const double startHeading = emulated.world().pose().heading;
    const uint8_t turnLeftFrame[] = {RONNY_HDR_TURN_LEFT};
    for (int i = 0; i < 20; ++i) {
        emulated.pcWrite(turnLeftFrame, sizeof turnLeftFrame);
        emulated.runUntil(emulated.now() + 50 * kWiringMs);
        emulated.pcRead();
    }
    emulated.runUntil(emulated.now() + 400 * kWiringMs); // stopped, the last relay sent
    emulated.pcRead();
    EXPECT_FALSE(emulated.crash());
    LeftTurn turn;
    // The world's heading grows clockwise as drawn (file rows downward).
    turn.trueDeg = -std::remainder(emulated.world().pose().heading - startHeading, 2 * sim::kPi) * 180.0 / sim::kPi;
    for (const sim::OdometryRelay &relay : emulated.pcStream().odometry())
        turn.reportedDeg += relay.rotationDeg;
    return turn;
}

} // namespace

TEST(RobotWiring, RightFrontOnAdc3PutsItsVoltageOnTheOtherChannel)
{
    const auto nominal = reportedDistances(false);
    EXPECT_NEAR(nominal[RONNY_IR_RIGHT_FRONT], 80, 6);
    EXPECT_NEAR(nominal[RONNY_IR_RIGHT_REAR], 140, 6);
    // The firmware reads the right front on ADC2: on this harness that is the rear one.
    const auto swapped = reportedDistances(true);
    EXPECT_NEAR(swapped[RONNY_IR_RIGHT_FRONT], 140, 6);
    EXPECT_NEAR(swapped[RONNY_IR_RIGHT_REAR], 80, 6);
    EXPECT_EQ(swapped[RONNY_IR_LEFT_FRONT], nominal[RONNY_IR_LEFT_FRONT]);
    EXPECT_EQ(swapped[RONNY_IR_FRONT], nominal[RONNY_IR_FRONT]);
}

TEST(RobotWiring, AStraightEncoderHarnessReversesTheReportedRotation)
{
    const LeftTurn crossed = turnLeft(true);
    EXPECT_GT(crossed.trueDeg, 20.0);
    EXPECT_GT(crossed.reportedDeg, 0.8 * crossed.trueDeg) << "the harness the firmware assumes";
    const LeftTurn straight = turnLeft(false);
    EXPECT_GT(straight.trueDeg, 20.0);
    EXPECT_LT(straight.reportedDeg, -0.8 * straight.trueDeg) << "the firmware sees a right turn";
}

TEST(RobotWiring, AButtonPressedHighReadsAsHeldAndTheRobotStartsAtPowerOn)
{
    sim::RobotProfile robot;
    robot.startPressedHigh = true;
    EmulatedRobot emulated(loadTestMaze("01-straight.txt"), projectImages(),
                           withRobot(robot, SwitchPosition::Autonomous));
    const sim::Pose start = emulated.world().pose();
    EXPECT_FALSE(emulated.peripherals(Unit::Control).gpio.level(board::kStartButton)) << "idle low";
    // Nobody presses: the firmware (pressed = low) takes the idle button for
    // a held one, as docs/bring-up.md warns, and starts.
    emulated.runUntil(1500 * kWiringMs);
    emulated.pcRead();
    EXPECT_FALSE(emulated.crash());
    EXPECT_EQ(emulated.pcStream().countOf(RONNY_MSG_AUTONOMOUS_MODE), 2u) << "power-on, then the start";
    const sim::Pose &pose = emulated.world().pose();
    EXPECT_GT((pose.position.x - start.position.x) * std::cos(start.heading) +
                  (pose.position.y - start.position.y) * std::sin(start.heading),
              100.0);
}

} // namespace ronny::emu::test
