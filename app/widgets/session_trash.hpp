// Deleting a recording safely: the recording and its side files (its note,
// its report; recording/side_files.hpp) go to the desktop's trash
// (QFile::moveToTrash: the freedesktop.org trash on Linux) and can be put
// back where they were. Where there is no trash, removing them for good is
// a separate call, made only after the user confirmed it.
#ifndef RONNY_WIDGETS_SESSION_TRASH_HPP
#define RONNY_WIDGETS_SESSION_TRASH_HPP

#include <QList>
#include <QString>
#include <QStringList>
#include <optional>

namespace ronny::widgets {

struct TrashedFile {
    QString original;
    QString inTrash;
};

struct TrashedRecording {
    QList<TrashedFile> files; // the recording first, then its side files
    QString recording() const { return files.isEmpty() ? QString() : files.front().original; }
};

// The recording and its side files in `paths` order: what deleting takes.
QStringList recordingFiles(const QString &recordingPath);

// Moves the recording, then its side files, to the trash. Nothing (and
// nothing moved) when the recording cannot go there: no trash on this
// system or for this folder; `problem` says why. A side file that cannot
// follow stays where it is, named in `problem`.
std::optional<TrashedRecording> moveRecordingToTrash(const QString &recordingPath, QString *problem);

// Puts the files back and drops their entries in the trash's info folder.
// Returns why it could not (the trash was emptied meanwhile, a file of that
// name was made since); empty when all are back.
QString restoreFromTrash(const TrashedRecording &trashed);

// Removes the recording and its side files for good; returns why one could
// not be removed (empty when all are gone).
QString removeRecordingForGood(const QString &recordingPath);

} // namespace ronny::widgets

#endif
