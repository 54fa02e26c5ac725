#include "cli/robot_port.hpp"

#include <cerrno>
#include <cstring>

#include <fcntl.h>
#include <poll.h>
#include <termios.h>
#include <unistd.h>

namespace ronny::cli {

static speed_t robotPortSpeed(int baud)
{
    switch (baud) {
    case 9600:
        return B9600;
    case 19200:
        return B19200;
    case 38400:
        return B38400;
    case 57600:
        return B57600;
    default:
        return B115200;
    }
}

RobotPort::RobotPort(const std::string &path, int baud)
{
    fd_ = ::open(path.c_str(), O_RDWR | O_NOCTTY | O_NONBLOCK);
    if (fd_ < 0) {
        error_ = "cannot open " + path + ": " + std::strerror(errno);
        return;
    }
    termios settings{};
    if (::isatty(fd_) && ::tcgetattr(fd_, &settings) == 0) {
        ::cfmakeraw(&settings);
        ::cfsetspeed(&settings, robotPortSpeed(baud));
        ::tcsetattr(fd_, TCSANOW, &settings);
    }
}

RobotPort::~RobotPort()
{
    if (fd_ >= 0)
        ::close(fd_);
}

bool RobotPort::write(const std::vector<uint8_t> &bytes)
{
    size_t done = 0;
    while (done < bytes.size()) {
        const ssize_t wrote = ::write(fd_, bytes.data() + done, bytes.size() - done);
        if (wrote > 0) {
            done += static_cast<size_t>(wrote);
        } else if (wrote < 0 && (errno == EAGAIN || errno == EINTR)) {
            pollfd entry{fd_, POLLOUT, 0};
            ::poll(&entry, 1, 50);
        } else {
            error_ = std::string("cannot write to the port: ") + std::strerror(errno);
            return false;
        }
    }
    return true;
}

std::vector<uint8_t> RobotPort::read(int waitMs)
{
    std::vector<uint8_t> bytes;
    pollfd entry{fd_, POLLIN, 0};
    if (::poll(&entry, 1, waitMs) <= 0)
        return bytes;
    uint8_t chunk[512];
    ssize_t got;
    while ((got = ::read(fd_, chunk, sizeof chunk)) > 0)
        bytes.insert(bytes.end(), chunk, chunk + got);
    return bytes;
}

} // namespace ronny::cli
