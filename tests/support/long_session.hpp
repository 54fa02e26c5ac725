// A long session file at the robot's relay rate, for speed figures: sensor
// relays at 5 Hz, odometry at 10 Hz, a position and a mapped square each
// second, and a drive command every 2 s.
#ifndef RONNY_TESTS_SUPPORT_LONG_SESSION_HPP
#define RONNY_TESTS_SUPPORT_LONG_SESSION_HPP

#include <QString>

namespace ronny::test {

// Writes `minutes` of session to path (replacing it); returns the records written.
int writeLongSession(const QString &path, int minutes);

// Writes a session that keeps the link full (115200 baud: a 230-byte record
// of sensor relays and odometry every 20 ms, as the station's recorder
// merges them), with a position and a mapped square each second, a mode
// change each minute and a drive command every 2 s, until the file holds
// about `bytes`; returns the session's length in microseconds.
uint64_t writeFullLinkSession(const QString &path, qint64 bytes);

} // namespace ronny::test

#endif
