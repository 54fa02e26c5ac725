// The project's three images on the emulated robot, measured on the pins
// and the bus against the 2015 board (2015 system section 11): what a
// logic analyser on the real boards would show.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "tests/firmware/emu/emu_test_support.hpp"

extern "C" {
#include "protocol/ronny_protocol.h"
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

    // On the pin: frames of ten bits (start, eight data, stop), every edge
    // inside a frame a whole number of bit times of 1/115200 s after its
    // start bit's falling edge.
    const double bitNs = 1e9 / 115200.0;
    const auto &changes = txd.changes();
    ASSERT_GE(changes.size(), 4u);
    int frames = 0;
    double worst = 0.0;
    for (size_t i = 0; i < changes.size(); ++i) {
        if (changes[i].level)
            continue; // a frame starts with a falling edge
        const SimTime start = changes[i].at;
        ++frames;
        size_t j = i + 1;
        for (; j < changes.size() && changes[j].at < start + static_cast<SimTime>(9.5 * bitNs); ++j) {
            const double bits = static_cast<double>(changes[j].at - start) / bitNs;
            worst = std::max(worst, std::abs(bits - std::round(bits)));
        }
        i = j - 1; // the stop bit holds the line high
    }
    EXPECT_LT(worst, 0.01) << "edges off the 115200-baud grid by " << worst << " bit";
    EXPECT_EQ(static_cast<uint32_t>(frames), robot->peripherals(Unit::Comm).usart.framesSent());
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

    // The control loop: Timer1 in CTC mode at /64, its compare interrupt
    // (2015: OCR1A 625, 499.2 Hz; the images use 624, 500.0 Hz).
    const auto &tick = robot->peripherals(Unit::Control).timers[1]->compareLine(0);
    EXPECT_NEAR(static_cast<double>(tick.requestsWhileEnabled()) / sim::seconds(robot->now()), 500.0, 1.0);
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

// A device of the test's own on the bus: at a quiet moment it sends a
// START and holds SCL low for a while, then a STOP, with no address between
// (so it addresses no unit). Every unit that wants the bus meanwhile waits
// for that STOP, and then they all start at the same moment.
class BusGuard : public I2cWire::Device {
public:
    explicit BusGuard(EmulatedRobot &robot) : robot_(robot), handle_(robot.wire().attach(this)) {}
    void linesChanged(SimTime, bool, bool) override {}
    void hold(SimTime at, SimTime duration)
    {
        robot_.at(at, [this, at, duration] {
            if (robot_.busMonitor().inTransfer()) { // not quiet: a little later
                hold(at + 100 * kUs, duration);
                return;
            }
            wire().pullSda(handle_, true, at);
            wire().pullScl(handle_, true, at + 1400);
            const SimTime release = at + duration;
            robot_.at(release, [this, release] { wire().pullScl(handle_, false, release); });
            robot_.at(release + 1400, [this, release] {
                releasedAt_ = release + 1400;
                wire().pullSda(handle_, false, releasedAt_); // STOP
            });
        });
    }
    SimTime releasedAt() const { return releasedAt_; }

private:
    I2cWire &wire() { return robot_.wire(); }
    EmulatedRobot &robot_;
    int handle_;
    SimTime releasedAt_ = 0;
};

TEST(Board, TwoMastersStartingAtOnceLoseNothingAndTheLoserRetries)
{
    auto robot = robotOn("01-straight.txt", SwitchPosition::Manual);
    BusGuard guard(*robot);
    robot->runUntil(200 * kMs);
    robot->pressStart();
    robot->runUntil(600 * kMs);
    const TwiCounters commBefore = robot->peripherals(Unit::Comm).twi.controller().counters();
    const TwiCounters sensorBefore = robot->peripherals(Unit::Sensor).twi.controller().counters();
    // Hold the bus 60 ms: a reading (every 40 ms) and a command from the PC
    // (the communication unit forwards it to the control unit) both wait.
    guard.hold(robot->now() + kMs, 60 * kMs);
    robot->runUntil(robot->now() + 10 * kMs);
    const uint8_t forward = RONNY_HDR_DRIVE_FORWARD;
    robot->pcWrite(&forward, 1);
    robot->runUntil(robot->now() + 60 * kMs);
    ASSERT_FALSE(robot->crash()) << robot->crash()->describe();

    const SimTime released = guard.releasedAt();
    ASSERT_GT(released, 0);
    std::vector<I2cTransfer> after; // the frames that waited
    for (const I2cTransfer &t : robot->busMonitor().transfers()) {
        if (t.start > released && t.start < released + 2 * kMs)
            after.push_back(t);
    }
    ASSERT_GE(after.size(), 2u);
    // The general call (address 0) wins every bit against SLA+W 0x12: the
    // readings that fell due while the bus was held (one or two in 60 ms at
    // one each 40 ms, as the readings' phase falls) go first, whole.
    const auto command = std::find_if(after.begin(), after.end(), [](const I2cTransfer &t) { return t.address() == 0x09; });
    ASSERT_NE(command, after.end()) << "the loser's frame arrived within 2 ms of the release";
    ASSERT_GE(command - after.begin(), 1);
    for (auto reading = after.begin(); reading != command; ++reading) {
        EXPECT_EQ(reading->address(), 0);
        EXPECT_EQ(reading->data.at(0), RONNY_HDR_SENSOR_READINGS);
        EXPECT_TRUE(reading->complete());
    }
    EXPECT_LE(command - after.begin(), 2);
    EXPECT_EQ(command->data.at(0), RONNY_HDR_DRIVE_FORWARD);
    EXPECT_TRUE(command->complete()) << "the loser's frame arrived, after a retry";
    const TwiCounters comm = robot->peripherals(Unit::Comm).twi.controller().counters();
    const TwiCounters sensor = robot->peripherals(Unit::Sensor).twi.controller().counters();
    EXPECT_EQ(comm.arbitrationLost - commBefore.arbitrationLost, 1u);
    EXPECT_EQ(sensor.arbitrationLost - sensorBefore.arbitrationLost, 0u);
}

} // namespace
} // namespace ronny::emu::test
