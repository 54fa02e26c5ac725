#include "os/pseudo_terminal.hpp"

#include <algorithm>
#include <cerrno>
#include <cstdlib>
#include <system_error>
#include <thread>

#include <fcntl.h>
#include <poll.h>
#include <sys/ioctl.h>
#include <termios.h>
#include <unistd.h>

namespace ronny::os {
namespace {

[[noreturn]] void throwErrno(const char *what)
{
    throw std::system_error(errno, std::generic_category(), what);
}

int millisecondsUntil(std::chrono::steady_clock::time_point deadline)
{
    using namespace std::chrono;
    const auto left = duration_cast<milliseconds>(deadline - steady_clock::now()).count();
    return static_cast<int>(std::clamp<long long>(left, 0, 1000));
}

} // namespace

PseudoTerminal::PseudoTerminal()
{
    master_ = ::posix_openpt(O_RDWR | O_NOCTTY | O_CLOEXEC);
    if (master_ < 0)
        throwErrno("posix_openpt");
    if (::grantpt(master_) != 0 || ::unlockpt(master_) != 0)
        throwErrno("grantpt/unlockpt");
    const char *name = ::ptsname(master_);
    if (!name)
        throwErrno("ptsname");
    path_ = name;
    // Termios settings made through the master apply to the slave side.
    termios settings{};
    if (::tcgetattr(master_, &settings) != 0)
        throwErrno("tcgetattr");
    ::cfmakeraw(&settings);
    if (::tcsetattr(master_, TCSANOW, &settings) != 0)
        throwErrno("tcsetattr");
    const int flags = ::fcntl(master_, F_GETFL);
    if (flags < 0 || ::fcntl(master_, F_SETFL, flags | O_NONBLOCK) != 0)
        throwErrno("fcntl O_NONBLOCK");
    // The master reports a hang-up only once a slave has been open and was
    // closed; opening and closing it once here makes "no client yet" visible.
    const int slave = ::open(path_.c_str(), O_RDWR | O_NOCTTY | O_CLOEXEC);
    if (slave < 0)
        throwErrno("open pseudo-terminal slave");
    ::close(slave);
}

PseudoTerminal::~PseudoTerminal()
{
    if (master_ >= 0)
        ::close(master_);
}

short PseudoTerminal::pollMaster(short events, int timeoutMs)
{
    pollfd entry{master_, events, 0};
    const int ready = ::poll(&entry, 1, timeoutMs);
    if (ready < 0 && errno != EINTR)
        throwErrno("poll");
    return ready > 0 ? entry.revents : 0;
}

void PseudoTerminal::discardInput()
{
    uint8_t chunk[4096];
    ssize_t got;
    while ((got = ::read(master_, chunk, sizeof chunk)) > 0)
        discarded_ += static_cast<uint64_t>(got);
}

bool PseudoTerminal::clientConnected() { return (pollMaster(POLLIN, 0) & POLLHUP) == 0; }

void PseudoTerminal::waitForClient()
{
    // While no client has it open, poll() reports POLLHUP at once, so sleep between looks.
    while (!clientConnected())
        std::this_thread::sleep_for(std::chrono::milliseconds(10));
}

bool PseudoTerminal::idleUntil(std::chrono::steady_clock::time_point deadline)
{
    for (;;) {
        const short events = pollMaster(POLLIN, millisecondsUntil(deadline));
        if (events & POLLHUP)
            return false;
        if (events & POLLIN)
            discardInput();
        if (std::chrono::steady_clock::now() >= deadline)
            return true;
    }
}

bool PseudoTerminal::write(const uint8_t *data, std::size_t length)
{
    while (length > 0) {
        const short events = pollMaster(POLLIN | POLLOUT, 1000);
        if (events & POLLHUP)
            return false;
        if (events & POLLIN)
            discardInput();
        if (!(events & POLLOUT))
            continue; // the client is not reading yet: wait
        const ssize_t written = ::write(master_, data, length);
        if (written < 0 && (errno == EAGAIN || errno == EINTR))
            continue;
        if (written < 0)
            return false; // EIO: the client is gone
        data += written;
        length -= static_cast<std::size_t>(written);
    }
    return true;
}

bool PseudoTerminal::exchange(int timeoutMs, std::vector<uint8_t> &received)
{
    const short events = pollMaster(POLLIN, timeoutMs);
    if (events & POLLHUP) {
        // No client: poll returns at once, so do the waiting here.
        std::this_thread::sleep_for(std::chrono::milliseconds(timeoutMs));
        return false;
    }
    if (events & POLLIN) {
        uint8_t chunk[4096];
        ssize_t got;
        while ((got = ::read(master_, chunk, sizeof chunk)) > 0)
            received.insert(received.end(), chunk, chunk + got);
    }
    return true;
}

void PseudoTerminal::writeAvailable(std::vector<uint8_t> &pending)
{
    while (!pending.empty()) {
        const ssize_t written = ::write(master_, pending.data(), pending.size());
        if (written <= 0)
            return; // full (EAGAIN) or the client just left: try again later
        pending.erase(pending.begin(), pending.begin() + written);
    }
}

void PseudoTerminal::drain(std::chrono::milliseconds limit)
{
    // Closing the master throws away what the client has not read yet, so
    // look at the slave's input queue through a descriptor of our own.
    const int slave = ::open(path_.c_str(), O_RDWR | O_NOCTTY | O_NONBLOCK | O_CLOEXEC);
    if (slave < 0)
        return;
    // Written bytes reach the slave's queue a little later (the kernel moves
    // them in the background), so the queue must stay empty for a while.
    constexpr int kEmptyLooksNeeded = 10;
    const auto deadline = std::chrono::steady_clock::now() + limit;
    int emptyLooks = 0;
    while (emptyLooks < kEmptyLooksNeeded && std::chrono::steady_clock::now() < deadline) {
        int unread = 0;
        if (::ioctl(slave, FIONREAD, &unread) != 0)
            break;
        emptyLooks = unread == 0 ? emptyLooks + 1 : 0;
        std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    ::close(slave);
}

} // namespace ronny::os
