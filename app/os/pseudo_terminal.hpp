// A new pseudo-terminal for `ronny replay --pty`, `ronny sim --pty` and
// `ronny-emu serve --pty`: this program holds the master side; a client (a
// ground station) opens the slave path as if it were the robot's serial port.
#ifndef RONNY_OS_PSEUDO_TERMINAL_HPP
#define RONNY_OS_PSEUDO_TERMINAL_HPP

#include <chrono>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace ronny::os {

class PseudoTerminal {
public:
    // Opens a pseudo-terminal in raw mode (no echo, no line editing, no
    // character translation). Throws std::system_error on failure.
    PseudoTerminal();
    ~PseudoTerminal();
    PseudoTerminal(const PseudoTerminal &) = delete;
    PseudoTerminal &operator=(const PseudoTerminal &) = delete;

    const std::string &path() const { return path_; } // e.g. /dev/pts/7

    // Blocks until a client has the slave open. Bytes the client sends are
    // read and discarded here and in the other calls (the robot does not answer).
    void waitForClient();

    // Whether the client still has the port open.
    bool clientConnected();

    // Reads and discards client bytes until `deadline`; false when the client
    // closes the port first.
    bool idleUntil(std::chrono::steady_clock::time_point deadline);

    // Writes all bytes to the client; false when the client closes the port first.
    bool write(const uint8_t *data, std::size_t length);

    // For a robot that listens: waits up to timeoutMs for client bytes and
    // appends them to `received`. Returns whether a client has the port open.
    bool exchange(int timeoutMs, std::vector<uint8_t> &received);

    // Writes what the client can take now without blocking; the rest stays
    // in `pending` for the next call.
    void writeAvailable(std::vector<uint8_t> &pending);

    // Waits until the client has read everything written, at most `limit`.
    void drain(std::chrono::milliseconds limit);

    uint64_t bytesDiscarded() const { return discarded_; }

private:
    // One poll of the master; returns its revents (0 on timeout).
    short pollMaster(short events, int timeoutMs);
    void discardInput();

    int master_ = -1;
    std::string path_;
    uint64_t discarded_ = 0;
};

} // namespace ronny::os

#endif
