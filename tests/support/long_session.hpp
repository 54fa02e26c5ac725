// A long session file at the robot's relay rate, for speed figures: sensor
// relays at 5 Hz, odometry at 10 Hz, a position and a mapped square each
// second, and a drive command every 2 s.
#ifndef RONNY_TESTS_SUPPORT_LONG_SESSION_HPP
#define RONNY_TESTS_SUPPORT_LONG_SESSION_HPP

#include <QString>

namespace ronny::test {

// Writes `minutes` of session to path (replacing it); returns the records written.
int writeLongSession(const QString &path, int minutes);

} // namespace ronny::test

#endif
