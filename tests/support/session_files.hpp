// What the session folder and a session file hold, for the recording tests.
#ifndef RONNY_TESTS_SUPPORT_SESSION_FILES_HPP
#define RONNY_TESTS_SUPPORT_SESSION_FILES_HPP

#include <QByteArray>
#include <QStringList>

#include "recording/reader.hpp"

namespace ronny::test {

// Every byte of one direction, the records joined in order.
QByteArray bytesOf(const recording::Recording &recording, recording::Direction direction);
// The session files of a folder, by name.
QStringList sessionFiles(const QString &directory);

} // namespace ronny::test

#endif
