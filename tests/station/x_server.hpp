// A real X server for the tests that need one (a window manager that
// places, stacks and minimises windows): Xvfb on a free display with the
// screen size asked for, and openbox managing it. Stopped on destruction.
#ifndef RONNY_TESTS_STATION_X_SERVER_HPP
#define RONNY_TESTS_STATION_X_SERVER_HPP

#include <QSize>
#include <QString>
#include <sys/types.h>

namespace ronny::test {

class XServer {
public:
    explicit XServer(QSize screen);
    ~XServer();
    XServer(const XServer &) = delete;
    XServer &operator=(const XServer &) = delete;

    // ":N" once the server runs; empty, with error() saying why, if not.
    QString display() const { return display_; }
    QString error() const { return error_; }

private:
    pid_t server_ = -1;
    pid_t windowManager_ = -1;
    QString display_;
    QString error_;
};

// Why the X tests are skipped in this run (empty: they run).
QString xSkipReason();
// The screen and the look of this run, "1280x720-font125-dark", for renders.
QString xLookName();

} // namespace ronny::test

#endif
