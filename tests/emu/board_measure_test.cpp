// The project's three images on the emulated robot, measured on the pins
// and the bus against the 2015 board (2015 system section 11): what a
// logic analyser on the real boards would show.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "emu_test_support.hpp"
#include "twi_controller.hpp"

extern "C" {
#include "ronny_protocol.h"
}

namespace ronny::emu::test {
namespace {

constexpr SimTime kMs = sim::kMillisecond;
constexpr SimTime kUs = sim::kMicrosecond;

std::unique_ptr<EmulatedRobot> robotOn(const std::string &maze, SwitchPosition mode = SwitchPosition::Autonomous)
{
    EmulatorOptions options;
    options.mode = mode;
    options.world.irNoiseScale = 0.0;
    return std::make_unique<EmulatedRobot>(loadTestMaze(maze), projectImages(), options);
}

// Runs until `until`, sending `header` from the PC every 50 ms (a held key).
void holdKey(EmulatedRobot &robot, uint8_t header, SimTime until)
{
    while (robot.now() < until) {
        robot.pcWrite(&header, 1);
        robot.runUntil(std::min(until, robot.now() + 50 * kMs));
        robot.pcRead();
        ASSERT_FALSE(robot.crash()) << robot.crash()->describe();
    }
}

// Distance the robot moved along the heading it had at the start (mm).
double forwardMm(const sim::Pose &from, const sim::Pose &to)
{
    return (to.position.x - from.position.x) * std::cos(from.heading) +
           (to.position.y - from.position.y) * std::sin(from.heading);
}

TEST(Board, SensorSendsReadingsAtTwentyFiveHertzByGeneralCallToBothOtherUnits)
{
    auto robot = robotOn("01-straight.txt");
    // Every status the receivers' TWIs report, in order.
    std::vector<uint8_t> control, comm;
    robot->peripherals(Unit::Control).twi.controller().onStatus = [&](uint8_t s, SimTime) { control.push_back(s); };
    robot->peripherals(Unit::Comm).twi.controller().onStatus = [&](uint8_t s, SimTime) { comm.push_back(s); };
    robot->runUntil(1600 * kMs);
    ASSERT_FALSE(robot->crash()) << robot->crash()->describe();

    std::vector<double> periodsMs;
    std::optional<SimTime> last;
    int readings = 0;
    for (const I2cTransfer &t : robot->busMonitor().transfers()) {
        if (t.address() != 0 || t.data.empty() || t.data[0] != RONNY_HDR_SENSOR_READINGS || t.start < 400 * kMs)
            continue;
        ++readings;
        EXPECT_EQ(t.data.size(), 11u) << "header and five 16-bit distances";
        EXPECT_TRUE(t.complete()) << "every byte acknowledged";
        if (last)
            periodsMs.push_back(sim::seconds(t.start - *last) * 1000.0);
        last = t.start;
    }
    // 1.2 s at 25 Hz; Timer1 CTC with OCR1A = 12500 at /64 gives 40.003 ms.
    EXPECT_NEAR(readings, 30, 1);
    EXPECT_NEAR(median(periodsMs), 40.003, 0.05);
    if (!periodsMs.empty()) {
        EXPECT_LT(*std::max_element(periodsMs.begin(), periodsMs.end()), 41.0) << "no reading lost or late";
    }

    // Each general call: address (0x70), eleven data bytes (0x90), STOP (0xA0).
    const auto frames = [](const std::vector<uint8_t> &statuses) {
        int count = 0;
        for (size_t i = 0; i + 12 < statuses.size(); ++i) {
            if (statuses[i] != twi_status::kSrGcallAck)
                continue;
            const bool data = std::all_of(statuses.begin() + static_cast<long>(i) + 1,
                                          statuses.begin() + static_cast<long>(i) + 12,
                                          [](uint8_t s) { return s == twi_status::kSrGcallDataAck; });
            count += data && statuses[i + 12] == twi_status::kSrStop ? 1 : 0;
        }
        return count;
    };
    EXPECT_GE(frames(control), readings) << "the control unit received every reading";
    EXPECT_GE(frames(comm), readings) << "the communication unit received every reading";
}

TEST(Board, CommunicationUnitTalksToThePcAt115200Baud)
{
    auto robot = robotOn("01-straight.txt");
    Chip &comm = robot->chip(Unit::Comm);
    PinRecorder txd(comm, robot->peripherals(Unit::Comm).gpio, kTxd0);
    std::vector<SerialByte> received;
    while (robot->now() < 3000 * kMs) {
        robot->runUntil(robot->now() + 100 * kMs);
        const auto bytes = robot->pcReadTimed();
        received.insert(received.end(), bytes.begin(), bytes.end());
    }
    ASSERT_FALSE(robot->crash()) << robot->crash()->describe();
    ASSERT_GE(received.size(), 11u) << "the unit relays the sensor readings to the PC";
    EXPECT_EQ(robot->serialLine().framingErrors(), 0u);

    // On the pin every level lasts a whole number of bit times of 1/115200 s.
    const double bitNs = 1e9 / 115200.0;
    const auto &changes = txd.changes();
    ASSERT_GE(changes.size(), 4u);
    double shortest = 1e12;
    for (size_t i = 1; i < changes.size(); ++i) {
        const double span = static_cast<double>(changes[i].at - changes[i - 1].at);
        shortest = std::min(shortest, span);
        const double bits = span / bitNs;
        if (bits < 12.0) { // within a frame or between back-to-back frames
            EXPECT_NEAR(bits, std::round(bits), 0.02) << "edge " << i;
        }
    }
    EXPECT_NEAR(shortest, bitNs, bitNs * 0.01) << "one bit: 8.68 us";
    // The PC's receiver decoded exactly what the unit's UART sent.
    EXPECT_EQ(robot->serialLine().bytesReceived(), robot->peripherals(Unit::Comm).usart.framesSent());
}

TEST(Board, ControlUnitDrivesTheMotorsAt153HzWithDirectionHighForForward)
{
    auto robot = robotOn("01-straight.txt", SwitchPosition::Manual);
    Chip &control = robot->chip(Unit::Control);
    Gpio &pins = robot->peripherals(Unit::Control).gpio;
    PinRecorder left(control, pins, board::kLeftMotorPwm), right(control, pins, board::kRightMotorPwm);
    robot->runUntil(200 * kMs);
    robot->pressStart();
    robot->runUntil(500 * kMs);

    const sim::Pose start = robot->world().pose();
    holdKey(*robot, RONNY_HDR_DRIVE_FORWARD, 1700 * kMs);
    EXPECT_TRUE(pins.level(board::kLeftMotorDirection)) << "forward: direction pins high";
    EXPECT_TRUE(pins.level(board::kRightMotorDirection));
    const double forward = forwardMm(start, robot->world().pose());
    EXPECT_GT(forward, 30.0) << "the robot moved forward";
    for (const PinRecorder *pwm : {&left, &right}) {
        const Waveform wave = measure(*pwm, 900 * kMs, 1600 * kMs);
        // Timer0 phase-correct PWM, prescaler 256: 20 MHz / (256 * 510).
        EXPECT_NEAR(wave.frequencyHz, 153.17, 0.3);
        EXPECT_GT(wave.duty, 0.1);
    }

    const sim::Pose turned = robot->world().pose();
    holdKey(*robot, RONNY_HDR_DRIVE_BACKWARD, 2900 * kMs);
    EXPECT_FALSE(pins.level(board::kLeftMotorDirection)) << "backward: direction pins low";
    EXPECT_FALSE(pins.level(board::kRightMotorDirection));
    EXPECT_LT(forwardMm(turned, robot->world().pose()), -30.0) << "the robot moved backward";

    // The control loop: Timer1 in CTC mode, OCR1A = 625 at /64: 499.2 Hz.
    const auto &tick = robot->peripherals(Unit::Control).timers[1]->compareLine(0);
    EXPECT_NEAR(static_cast<double>(tick.requestsWhileEnabled()) / sim::seconds(robot->now()), 499.2, 2.0);
}

TEST(Board, SensorUnitSetsTheTapeReferenceHalfwayFromTheFloorToFiveVolts)
{
    auto robot = robotOn("01-straight.txt");
    PinRecorder reference(robot->chip(Unit::Sensor), robot->peripherals(Unit::Sensor).gpio, board::kReferencePwm);
    robot->runUntil(300 * kMs);
    ASSERT_FALSE(robot->crash()) << robot->crash()->describe();
    const Waveform wave = measure(reference, 250 * kMs, 252 * kMs);
    // Timer0 fast PWM at clk/1: 20 MHz / 256.
    EXPECT_NEAR(wave.frequencyHz, 78125.0, 50.0);
    // Calibrated at power-on on the start area's floor: v = its 8-bit
    // reading, OCR0B = v + (255 - v) / 2, duty (OCR0B + 1) / 256.
    const int floor8 = static_cast<int>(sim::kFloorReflectanceVolts * 1024.0) >> 2;
    bool matches = false;
    for (int v = floor8 - 2; v <= floor8 + 2; ++v)
        matches = matches || std::abs(wave.duty - (v + (255 - v) / 2 + 1) / 256.0) < 0.5 / 256.0;
    EXPECT_TRUE(matches) << "duty " << wave.duty << " for a floor reading near " << floor8;
}

// A fourth master of the test's own: it takes the bus (START, an address
// nobody answers) and holds SCL low for a while before its STOP, so that
// the units' frames wait and then all start at once.
class BusHog : public TwiHost {
public:
    BusHog(EmulatedRobot &robot) : robot_(robot), twi_("hog", *this, robot.wire()) { twi_.twbr = 20; }
    void holdFor(SimTime start, SimTime duration)
    {
        release_ = start + duration;
        robot_.at(start, [this, start] {
            twi_.writeTwcr((1u << mega::kTwen) | (1u << mega::kTwsta) | (1u << mega::kTwie), start);
        });
    }
    SimTime releasedAt() const { return releasedAt_; }
    uint32_t cpuHz() const override { return 20000000; }
    void scheduleOnBus(SimTime at, std::function<void()> action) override
    {
        robot_.at(std::max(at, robot_.now()), std::move(action));
    }
    void twiInterrupt(bool requested) override
    {
        if (!requested)
            return;
        const uint8_t go = (1u << mega::kTwint) | (1u << mega::kTwen) | (1u << mega::kTwie);
        if (twi_.status() == twi_status::kStart) {
            twi_.writeTwdr(0x7F << 1);
            robot_.at(robot_.now() + kUs, [this, go] { twi_.writeTwcr(go, robot_.now()); });
        } else if (twi_.status() == twi_status::kMtSlaNack) {
            robot_.at(release_, [this, go] {
                releasedAt_ = robot_.now();
                twi_.writeTwcr(go | (1u << mega::kTwsto), robot_.now());
            });
        }
    }

private:
    EmulatedRobot &robot_;
    TwiController twi_;
    SimTime release_ = 0, releasedAt_ = 0;
};

TEST(Board, TwoMastersStartingAtOnceLoseNothingAndTheLoserRetries)
{
    auto robot = robotOn("01-straight.txt", SwitchPosition::Manual);
    BusHog hog(*robot);
    robot->runUntil(200 * kMs);
    robot->pressStart();
    robot->runUntil(600 * kMs);
    const TwiCounters commBefore = robot->peripherals(Unit::Comm).twi.controller().counters();
    const TwiCounters sensorBefore = robot->peripherals(Unit::Sensor).twi.controller().counters();
    // Hold the bus 60 ms: a reading (every 40 ms) and a command from the PC
    // (the communication unit forwards it to the control unit) both wait.
    hog.holdFor(robot->now() + kMs, 60 * kMs);
    robot->runUntil(robot->now() + 10 * kMs);
    const uint8_t forward = RONNY_HDR_DRIVE_FORWARD;
    robot->pcWrite(&forward, 1);
    robot->runUntil(robot->now() + 60 * kMs);
    ASSERT_FALSE(robot->crash()) << robot->crash()->describe();

    const SimTime released = hog.releasedAt();
    ASSERT_GT(released, 0);
    std::vector<I2cTransfer> after;
    for (const I2cTransfer &t : robot->busMonitor().transfers()) {
        if (t.start >= released && t.start < released + 2 * kMs)
            after.push_back(t);
    }
    ASSERT_GE(after.size(), 2u);
    // The general call (address 0) wins every bit against SLA+W 0x12.
    EXPECT_EQ(after[0].address(), 0);
    EXPECT_EQ(after[0].data.at(0), RONNY_HDR_SENSOR_READINGS);
    EXPECT_TRUE(after[0].complete());
    EXPECT_EQ(after[1].address(), 0x09);
    EXPECT_EQ(after[1].data.at(0), RONNY_HDR_DRIVE_FORWARD);
    EXPECT_TRUE(after[1].complete()) << "the loser's frame arrived, after a retry";
    const TwiCounters comm = robot->peripherals(Unit::Comm).twi.controller().counters();
    const TwiCounters sensor = robot->peripherals(Unit::Sensor).twi.controller().counters();
    EXPECT_EQ(comm.arbitrationLost - commBefore.arbitrationLost, 1u);
    EXPECT_EQ(sensor.arbitrationLost - sensorBefore.arbitrationLost, 0u);
}

} // namespace
} // namespace ronny::emu::test
