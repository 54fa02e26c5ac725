// What the session list knows of one file of the session folder: read from
// its header and its end (recording::readSessionSummary), and its note from
// its side file, so a folder of long, damaged or foreign files lists in the
// same short time as one of short sessions. A file that is no recording is
// listed all the same, with the reason.
#ifndef RONNY_WIDGETS_SESSION_INFO_HPP
#define RONNY_WIDGETS_SESSION_INFO_HPP

#include <QList>
#include <QString>
#include <optional>

#include "recording/session_header.hpp"

namespace ronny::widgets {

struct SessionInfo {
    QString path;
    QString started; // local date and time of the header's start_time ("" when unreadable)
    double durationSeconds = 0;
    qint64 sizeBytes = 0;
    QString problem; // why the file is not readable or what damage it has
    std::optional<recording::SessionHeader> header; // link kind and settings, when readable
    bool sample = false; // a sample recording that ships with the station
    QString note;        // the note of its side file
    QString noteProblem; // why the note cannot be shown

    // "serial", "simulator" ("" when unreadable).
    QString linkKind() const;
    // The serial port or the simulator's maze ("" when the header names none).
    QString portOrMaze() const;
    // Both: "simulator: 09-goal-far.txt", "serial: /dev/rfcomm0".
    QString linkText() const;
    // The same session as read now (its length grew, a note was written).
    bool sameAs(const SessionInfo &other) const;
};

// Reads one session file and its note (any thread).
SessionInfo readSession(const QString &path);
// Reads the sessions of a folder, newest first (any thread): every
// *.ronnyrec file, readable or not, then every other file but the
// recordings' side files (by name; what they are not says why).
QList<SessionInfo> listSessions(const QString &directory);

} // namespace ronny::widgets

#endif
