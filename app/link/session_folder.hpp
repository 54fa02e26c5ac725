// The session folder's size limit: after a new session file is made, the
// oldest session files go, with their side files (recording/side_files.hpp),
// until the folder's sessions fit (never the one being written).
#ifndef RONNY_LINK_SESSION_FOLDER_HPP
#define RONNY_LINK_SESSION_FOLDER_HPP

#include <QString>
#include <QStringList>

namespace ronny::link {

// Removes the oldest "*.ronnyrec" files of `directory` (by name: names are
// dates and times) until the rest take at most maxBytes; keeps `current`.
// Returns the files removed.
QStringList trimSessionFolder(const QString &directory, qint64 maxBytes, const QString &current);

} // namespace ronny::link

#endif
