// What the session folder and a session file hold, for the recording tests.
#ifndef RONNY_TESTS_SUPPORT_SESSION_FILES_HPP
#define RONNY_TESTS_SUPPORT_SESSION_FILES_HPP

#include <QByteArray>
#include <QStringList>
#include <cstdint>
#include <string>
#include <utility>

#include "recording/reader.hpp"

namespace ronny::test {

// Every byte of one direction, the records joined in order.
QByteArray bytesOf(const recording::Recording &recording, recording::Direction direction);
// The session files of a folder, by name.
QStringList sessionFiles(const QString &directory);

// A session file as the station writes it: the header of `link` with its
// one setting, started at startUnixUs, and a position report every 0.5 s
// up to lastUs. False when it could not be written.
bool writeSessionFile(const QString &path, const std::string &link, const std::pair<std::string, std::string> &setting,
                      uint64_t lastUs, int64_t startUnixUs = 1765000000000000);

} // namespace ronny::test

#endif
