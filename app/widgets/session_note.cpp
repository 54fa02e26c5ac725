#include "widgets/session_note.hpp"

#include <QCoreApplication>
#include <QFile>
#include <QFileInfo>
#include <QLocale>
#include <QObject>
#include <QSaveFile>

#include "recording/side_files.hpp"

namespace ronny::widgets {

QString notePath(const QString &recordingPath)
{
    return QString::fromStdString(recording::sideFilePath(recordingPath.toStdString(), "note.txt"));
}

StoredNote readNote(const QString &recordingPath)
{
    StoredNote note;
    QFile file(notePath(recordingPath));
    if (!file.exists()) {
        return note;
    }
    if (file.size() > kMaxNoteBytes) {
        note.problem = QCoreApplication::translate("SessionNote", "note file of %1, more than a note holds (%2): not shown")
                           .arg(QLocale().formattedDataSize(file.size(), 0), QLocale().formattedDataSize(kMaxNoteBytes, 0));
        return note;
    }
    if (!file.open(QIODevice::ReadOnly)) {
        note.problem = QCoreApplication::translate("SessionNote", "cannot read the note: %1").arg(file.errorString());
        return note;
    }
    note.text = QString::fromUtf8(file.read(kMaxNoteBytes));
    return note;
}

QString writeNote(const QString &recordingPath, const QString &text)
{
    const QString path = notePath(recordingPath);
    if (text.isEmpty()) {
        if (QFile::exists(path) && !QFile::remove(path)) {
            return QCoreApplication::translate("SessionNote", "cannot remove the note file %1").arg(QFileInfo(path).fileName());
        }
        return {};
    }
    const QByteArray bytes = text.toUtf8();
    if (bytes.size() > kMaxNoteBytes) {
        return QCoreApplication::translate("SessionNote", "The note is %1; a note holds %2. Shorten it (or keep long text in a file of its own).")
            .arg(QLocale().formattedDataSize(bytes.size(), 0), QLocale().formattedDataSize(kMaxNoteBytes, 0));
    }
    QSaveFile file(path);
    if (!file.open(QIODevice::WriteOnly) || file.write(bytes) != bytes.size() || !file.commit()) {
        return QCoreApplication::translate("SessionNote", "cannot store the note beside %1: %2")
            .arg(QFileInfo(recordingPath).fileName(), file.errorString());
    }
    return {};
}

} // namespace ronny::widgets
