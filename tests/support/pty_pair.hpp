// A pseudo-terminal pair for tests: the station opens the slave side by its
// path, like a serial port; the test plays the robot on the master side.
//
// The pair can be given a stable path (a symbolic link in a folder of the
// test's), so a test can drop the peer and bring a new one up under the same
// name, as /dev/rfcomm0 does when a Bluetooth link comes back.
#ifndef RONNY_TESTS_SUPPORT_PTY_PAIR_HPP
#define RONNY_TESTS_SUPPORT_PTY_PAIR_HPP

#include <QByteArray>
#include <QString>
#include <cstdint>
#include <vector>

namespace ronny::test {

// One chunk read from the master side with the monotonic time it was read.
struct TimedBytes {
    int64_t atNs;
    QByteArray bytes;
};

class PtyPair {
public:
    PtyPair();  // throws std::runtime_error when no pseudo-terminal can be opened
    ~PtyPair();
    PtyPair(const PtyPair &) = delete;
    PtyPair &operator=(const PtyPair &) = delete;

    QString slavePath() const { return slavePath_; }
    bool isOpen() const { return master_ >= 0; }

    // Robot -> station.
    void write(const QByteArray &bytes);
    // Station -> robot: everything readable now (non-blocking).
    QByteArray readAvailable();
    // Reads for `durationMs`, processing Qt events in between, and returns
    // the chunks with their arrival times.
    std::vector<TimedBytes> collect(int durationMs);
    // Closes the master side: the station sees the port fail.
    void close();

private:
    int master_ = -1;
    QString slavePath_;
};

} // namespace ronny::test

#endif
