#include "widgets/session_trash.hpp"

#include <QCoreApplication>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QObject>
#include <QStandardPaths>

#include "recording/side_files.hpp"

namespace ronny::widgets {

namespace {
// The freedesktop.org trash keeps TRASH/files/NAME with TRASH/info/NAME.trashinfo.
QString trashInfoOf(const QString &inTrash)
{
    const QFileInfo file(inTrash);
    return file.dir().filePath(QStringLiteral("../info/%1.trashinfo").arg(file.fileName()));
}

// The home trash, made when missing (the trash's rules ask for it to be
// made at once, for the user alone); false when it cannot be.
bool homeTrashUsable()
{
    const QString trash =
        QDir(QStandardPaths::writableLocation(QStandardPaths::GenericDataLocation)).filePath(QStringLiteral("Trash"));
    if (QFileInfo(trash).isDir()) {
        return true;
    }
    if (!QDir().mkpath(trash)) {
        return false;
    }
    QFile::setPermissions(trash, QFileDevice::ReadOwner | QFileDevice::WriteOwner | QFileDevice::ExeOwner);
    return true;
}

// One file to the trash. Qt 6.4 reports success when it could make no trash
// at all and moves the file into files/ of the current folder instead,
// naming it by a relative path: so no home trash, no trashing, and a file
// that did not reach a trash is put back at once.
bool moveOneToTrash(const QString &path, QString *inTrash)
{
    if (!homeTrashUsable() || !QFile::moveToTrash(path, inTrash)) {
        return false;
    }
    if (QFileInfo(*inTrash).isAbsolute()) {
        return true;
    }
    const QString strayInfo = trashInfoOf(*inTrash);
    QFile::rename(*inTrash, path);
    QFile::remove(strayInfo);
    return false;
}
} // namespace

QStringList recordingFiles(const QString &recordingPath)
{
    QStringList files{recordingPath};
    for (const std::string &side : recording::sideFilesOf(recordingPath.toStdString())) {
        files << QString::fromStdString(side);
    }
    return files;
}

std::optional<TrashedRecording> moveRecordingToTrash(const QString &recordingPath, QString *problem)
{
    TrashedRecording trashed;
    QStringList stayed;
    for (const QString &path : recordingFiles(recordingPath)) {
        QString inTrash;
        if (!moveOneToTrash(path, &inTrash)) {
            if (trashed.files.isEmpty()) {
                if (problem) {
                    *problem = QCoreApplication::translate("SessionTrash", "There is no trash for %1 on this system.").arg(QDir::toNativeSeparators(path));
                }
                return std::nullopt;
            }
            stayed << QFileInfo(path).fileName();
            continue;
        }
        trashed.files << TrashedFile{path, inTrash};
    }
    if (problem) {
        *problem = stayed.isEmpty() ? QString()
                                    : QCoreApplication::translate("SessionTrash", "%1 could not go to the trash and stayed.").arg(stayed.join(QStringLiteral(", ")));
    }
    return trashed;
}

QString restoreFromTrash(const TrashedRecording &trashed)
{
    QStringList failed;
    for (const TrashedFile &file : trashed.files) {
        if (QFileInfo::exists(file.original)) {
            failed << QCoreApplication::translate("SessionTrash", "%1 exists again").arg(QFileInfo(file.original).fileName());
            continue;
        }
        if (!QFile::rename(file.inTrash, file.original)) {
            failed << QCoreApplication::translate("SessionTrash", "%1 is no longer in the trash").arg(QFileInfo(file.original).fileName());
            continue;
        }
        QFile::remove(trashInfoOf(file.inTrash));
    }
    return failed.isEmpty() ? QString() : QCoreApplication::translate("SessionTrash", "Could not put everything back: %1.").arg(failed.join(QStringLiteral("; ")));
}

QString removeRecordingForGood(const QString &recordingPath)
{
    QStringList failed;
    for (const QString &path : recordingFiles(recordingPath)) {
        QFile file(path);
        if (!file.remove()) {
            failed << QCoreApplication::translate("SessionTrash", "%1 (%2)").arg(QFileInfo(path).fileName(), file.errorString());
        }
    }
    return failed.isEmpty() ? QString() : QCoreApplication::translate("SessionTrash", "Could not delete %1.").arg(failed.join(QStringLiteral(", ")));
}

} // namespace ronny::widgets
