// A robot's serial port for the `ronny` commands that talk to a robot: the
// Bluetooth serial port (/dev/rfcomm0), a USB serial adapter, or the
// pseudo-terminal of `ronny sim --pty` / `ronny emu --pty`. Opened raw (no
// echo, no line discipline) at the robot's baud rate.
#ifndef RONNY_CLI_ROBOT_PORT_HPP
#define RONNY_CLI_ROBOT_PORT_HPP

#include <cstdint>
#include <string>
#include <vector>

namespace ronny::cli {

class RobotPort {
public:
    // Opens `path`; ok() says whether it worked, error() why not.
    RobotPort(const std::string &path, int baud);
    ~RobotPort();
    RobotPort(const RobotPort &) = delete;
    RobotPort &operator=(const RobotPort &) = delete;

    bool ok() const { return fd_ >= 0; }
    const std::string &error() const { return error_; }

    // Writes the whole frame; false (error() set) when the port refused it.
    bool write(const std::vector<uint8_t> &bytes);
    // What arrives within `waitMs` (empty when nothing did).
    std::vector<uint8_t> read(int waitMs);

private:
    int fd_ = -1;
    std::string error_;
};

} // namespace ronny::cli

#endif
