// A session's note: what the team wants to remember about a run ("KP 3400,
// drifted left on the long corridor"), any text, kept as UTF-8 in a side
// file beside the recording (recording/side_files.hpp: NAME.ronnyrec.note.txt),
// so it travels with the recording and any editor reads it. Written
// through a temporary file and renamed over the old one: a failed write
// (a full disk, a read-only folder) leaves the note stored before intact.
#ifndef RONNY_WIDGETS_SESSION_NOTE_HPP
#define RONNY_WIDGETS_SESSION_NOTE_HPP

#include <QString>

namespace ronny::widgets {

// A note is a paragraph or a page, not a log: longer ones are refused with
// the reason (and a note file grown beyond this outside the station is not
// read), so listing a folder reads at most this much per session.
constexpr qint64 kMaxNoteBytes = 64 * 1024;

QString notePath(const QString &recordingPath);

struct StoredNote {
    QString text;    // empty when there is none
    QString problem; // why the note file cannot be shown; empty when fine
};

// Any thread.
StoredNote readNote(const QString &recordingPath);

// Stores `text` as the recording's note (an empty text removes the file).
// Returns why it could not; empty when stored.
QString writeNote(const QString &recordingPath, const QString &text);

} // namespace ronny::widgets

#endif
