#include "tests/support/pty_pair.hpp"

#include <QCoreApplication>
#include <QElapsedTimer>
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <fcntl.h>
#include <stdexcept>
#include <termios.h>
#include <unistd.h>

#include "link/monotonic_clock.hpp"

namespace ronny::test {

PtyPair::PtyPair()
{
    master_ = posix_openpt(O_RDWR | O_NOCTTY | O_NONBLOCK);
    if (master_ < 0 || grantpt(master_) != 0 || unlockpt(master_) != 0) {
        throw std::runtime_error(std::string("posix_openpt failed: ") + std::strerror(errno));
    }
    const char *name = ptsname(master_);
    if (!name) {
        throw std::runtime_error("ptsname failed");
    }
    slavePath_ = QString::fromLocal8Bit(name);
    // Raw mode from the start (on Linux the master's termios are the pair's):
    // no echo and no newline translation before the station configures it.
    termios settings{};
    tcgetattr(master_, &settings);
    cfmakeraw(&settings);
    tcsetattr(master_, TCSANOW, &settings);
}

PtyPair::~PtyPair() { close(); }

void PtyPair::write(const QByteArray &bytes)
{
    qsizetype done = 0;
    while (done < bytes.size()) {
        const ssize_t n = ::write(master_, bytes.constData() + done, static_cast<size_t>(bytes.size() - done));
        if (n < 0 && errno != EAGAIN && errno != EINTR) {
            throw std::runtime_error(std::string("pty write failed: ") + std::strerror(errno));
        }
        done += n > 0 ? n : 0;
    }
}

QByteArray PtyPair::readAvailable()
{
    QByteArray result;
    char buffer[4096];
    for (;;) {
        const ssize_t n = ::read(master_, buffer, sizeof buffer);
        if (n <= 0) {
            break; // EAGAIN: nothing more now; EIO: no slave open
        }
        result.append(buffer, n);
    }
    return result;
}

std::vector<TimedBytes> PtyPair::collect(int durationMs)
{
    std::vector<TimedBytes> chunks;
    QElapsedTimer timer;
    timer.start();
    while (timer.elapsed() < durationMs) {
        QCoreApplication::processEvents(QEventLoop::AllEvents, 1);
        QByteArray bytes = readAvailable();
        if (!bytes.isEmpty()) {
            chunks.push_back({ronny::link::monotonicNs(), bytes});
        }
        usleep(500);
    }
    return chunks;
}

void PtyPair::close()
{
    if (master_ >= 0) {
        ::close(master_);
        master_ = -1;
    }
}

} // namespace ronny::test
