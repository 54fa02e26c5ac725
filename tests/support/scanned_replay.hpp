// Opening a replay in tests and waiting for its one read of the file (on a
// thread: ReplayScan), after which it can play and seek.
#ifndef RONNY_TESTS_SUPPORT_SCANNED_REPLAY_HPP
#define RONNY_TESTS_SUPPORT_SCANNED_REPLAY_HPP

#include <QString>

#include "session/session.hpp"

namespace ronny::test {

// Session::openReplay, then events processed until the file was read
// through; false when it could not be opened or read in `timeoutMs`.
bool openScannedReplay(session::Session &session, const QString &path, int timeoutMs = 30000);

} // namespace ronny::test

#endif
