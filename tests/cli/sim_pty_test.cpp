// `ronny sim --pty` through a real pseudo-terminal, as a ground station
// would use it: manual driving at 20 Hz moves the robot (the odometry
// relayed to the PC shows it) and the robot is stationary within 200 ms
// after the commands stop.
#include <gtest/gtest.h>

#include <chrono>
#include <cstring>
#include <string>
#include <thread>
#include <vector>

#include <fcntl.h>
#include <poll.h>
#include <termios.h>
#include <unistd.h>

extern "C" {
#include "protocol/ronny_protocol.h"
}

#include "tests/support/process_runner.hpp"

namespace {

using Clock = std::chrono::steady_clock;

struct Arrival {
    double atS; // since the port was opened
    ronny_message message;
};

// The client side: opens the terminal like a serial port and decodes what
// arrives, with arrival times.
class ClientPort {
public:
    explicit ClientPort(const std::string &path) : begin_(Clock::now())
    {
        fd_ = ::open(path.c_str(), O_RDWR | O_NOCTTY | O_NONBLOCK);
        termios raw{};
        if (fd_ >= 0 && ::tcgetattr(fd_, &raw) == 0) {
            ::cfmakeraw(&raw);
            ::tcsetattr(fd_, TCSANOW, &raw);
        }
        ronny_decoder_init(&decoder_, RONNY_DIALECT_STANDARD);
    }
    ~ClientPort()
    {
        if (fd_ >= 0)
            ::close(fd_);
    }
    bool isOpen() const { return fd_ >= 0; }
    double now() const { return std::chrono::duration<double>(Clock::now() - begin_).count(); }

    bool send(const uint8_t *frame, size_t length)
    {
        return ::write(fd_, frame, length) == static_cast<ssize_t>(length);
    }

    // Reads and decodes until `untilS` seconds after opening.
    void readUntil(double untilS)
    {
        while (now() < untilS) {
            pollfd entry{fd_, POLLIN, 0};
            ::poll(&entry, 1, 5);
            uint8_t chunk[512];
            ssize_t got;
            while ((got = ::read(fd_, chunk, sizeof chunk)) > 0) {
                nowS_ = now();
                ronny_decoder_feed(&decoder_, chunk, static_cast<size_t>(got), &ClientPort::onEvent, this);
            }
        }
    }

    const std::vector<Arrival> &arrivals() const { return arrivals_; }
    uint32_t decoderErrors() const
    {
        return decoder_.counters.errors[RONNY_ERROR_UNKNOWN_HEADER] +
               decoder_.counters.errors[RONNY_ERROR_INVALID_PAYLOAD];
    }

private:
    static void onEvent(void *context, const ronny_event *event)
    {
        auto *self = static_cast<ClientPort *>(context);
        if (event->kind == RONNY_EVENT_MESSAGE)
            self->arrivals_.push_back({self->nowS_, event->message});
    }

    int fd_ = -1;
    Clock::time_point begin_;
    ronny_decoder decoder_;
    double nowS_ = 0;
    std::vector<Arrival> arrivals_;
};

} // namespace

TEST(SimPty, ManualDrivingMovesTheRobotAndItStopsWithin200ms)
{
    ronny::test::BackgroundProcess sim({RONNY_CLI_PATH, "sim", "--maze", RONNY_MAZES_DIR "/01-straight.txt", "--mode", "manual", "--pty"});
    ASSERT_TRUE(sim.started());
    const std::string path = sim.readLine(std::chrono::seconds(10));
    ASSERT_EQ(path.rfind("/dev/", 0), 0u) << "first line: " << path;

    ClientPort port(path);
    ASSERT_TRUE(port.isOpen()) << std::strerror(errno);
    port.readUntil(0.5);
    uint8_t frame[RONNY_MAX_FRAME];
    const size_t length = ronny_pack_drive_forward(frame, sizeof frame);
    double lastSentS = 0;
    for (int i = 0; i < 20; ++i) { // 20 Hz for one second
        ASSERT_TRUE(port.send(frame, length));
        lastSentS = port.now();
        port.readUntil(0.5 + 0.05 * (i + 1));
    }
    port.readUntil(lastSentS + 1.5);
    EXPECT_EQ(sim.stop(), 0);

    int drivenMm = 0, lateMm = 0, sensorRelays = 0;
    // A relay sums up to 200 ms of motion, so motion up to 200 ms after the
    // last command may show in relays until 400 ms after it (plus slack for
    // the pacing of the tool and this test).
    const double lateFromS = lastSentS + 0.2 + 0.2 + 0.05;
    for (const Arrival &arrival : port.arrivals()) {
        if (arrival.message.id == RONNY_MSG_SENSOR_RELAY)
            ++sensorRelays;
        if (arrival.message.id != RONNY_MSG_ODOMETRY)
            continue;
        drivenMm += arrival.message.u.odometry.distance_mm;
        if (arrival.atS > lateFromS)
            lateMm += std::abs(arrival.message.u.odometry.distance_mm);
    }
    EXPECT_GT(sensorRelays, 5) << "the link delivered little";
    EXPECT_GT(drivenMm, 100) << "drive_forward did not move the robot forward";
    EXPECT_LE(lateMm, 3) << "the robot still moved later than 200 ms after the last command";
    EXPECT_EQ(port.decoderErrors(), 0u);
}

TEST(SimPty, AutonomousModePressesStartWhenTheClientOpensThePort)
{
    ronny::test::BackgroundProcess sim({RONNY_CLI_PATH, "sim", "--maze", RONNY_MAZES_DIR "/01-straight.txt", "--pty"});
    ASSERT_TRUE(sim.started());
    const std::string path = sim.readLine(std::chrono::seconds(10));
    ASSERT_EQ(path.rfind("/dev/", 0), 0u) << "first line: " << path;
    // Nobody has the port open yet: the robot waits at the start.
    std::this_thread::sleep_for(std::chrono::seconds(2));
    ClientPort port(path);
    ASSERT_TRUE(port.isOpen());
    // Entering the maze takes a few seconds; then the entrance square is mapped.
    double mappedAtS = -1;
    while (mappedAtS < 0 && port.now() < 10.0) {
        port.readUntil(port.now() + 0.1);
        for (const Arrival &arrival : port.arrivals())
            if (arrival.message.id == RONNY_MSG_MAPPED_SQUARE && arrival.message.u.coordinates.x == 16 &&
                arrival.message.u.coordinates.y == 16)
                mappedAtS = arrival.atS;
    }
    // Entering takes about 0.45 s at full speed; bytes of a mission started
    // before the port opened would all arrive at once, right at the open.
    EXPECT_GT(mappedAtS, 0.3) << "mapped before the client could have started the mission";
    EXPECT_LT(mappedAtS, 10.0) << "the start button was not pressed";
    EXPECT_EQ(sim.stop(), 0);
}
