#include "widgets/session_info.hpp"

#include <QDateTime>
#include <QDir>
#include <QFileInfo>
#include <algorithm>

#include "recording/session_summary.hpp"
#include "widgets/session_note.hpp"

namespace ronny::widgets {

namespace {
QString settingOf(const SessionInfo &info, const char *key)
{
    const auto value = info.header ? info.header->setting(key) : std::nullopt;
    return value ? QString::fromStdString(*value) : QString();
}
} // namespace

QString SessionInfo::linkKind() const { return header ? QString::fromStdString(header->link) : QString(); }

QString SessionInfo::portOrMaze() const
{
    const QString port = settingOf(*this, "port");
    return port.isEmpty() ? settingOf(*this, "maze") : port;
}

QString SessionInfo::linkText() const
{
    const QString where = portOrMaze();
    return where.isEmpty() ? linkKind() : QStringLiteral("%1: %2").arg(linkKind(), where);
}

bool SessionInfo::sameAs(const SessionInfo &other) const
{
    return path == other.path && started == other.started && durationSeconds == other.durationSeconds &&
           sizeBytes == other.sizeBytes && problem == other.problem && sample == other.sample &&
           note == other.note && noteProblem == other.noteProblem && linkText() == other.linkText();
}

SessionInfo readSession(const QString &path)
{
    SessionInfo info;
    info.path = QFileInfo(path).absoluteFilePath();
    const recording::SessionSummary summary = recording::readSessionSummary(info.path.toStdString());
    info.sizeBytes = static_cast<qint64>(summary.fileSize);
    if (summary.header && summary.header->startUnixUs != 0) { // 0: the header's start_time was unreadable
        info.started = QDateTime::fromMSecsSinceEpoch(summary.header->startUnixUs / 1000)
                           .toString(QStringLiteral("yyyy-MM-dd HH:mm:ss"));
    }
    info.durationSeconds = static_cast<double>(summary.durationUs) / 1e6;
    info.problem = QString::fromStdString(summary.problem);
    info.header = summary.header;
    const StoredNote note = readNote(info.path);
    info.note = note.text;
    info.noteProblem = note.problem;
    return info;
}

QList<SessionInfo> listSessions(const QString &directory)
{
    QList<SessionInfo> sessions;
    const QDir dir(directory);
    // File names are dates and times: the name order is the time order.
    const QStringList recordings = dir.entryList({QStringLiteral("*.ronnyrec")}, QDir::Files, QDir::Name | QDir::Reversed);
    for (const QString &name : recordings) {
        sessions << readSession(dir.filePath(name));
    }
    // Anything else but the recordings' side files is listed after them, as
    // what it is, so nothing in the folder goes unseen.
    for (const QString &name : dir.entryList(QDir::Files, QDir::Name)) {
        const bool sideFile = std::any_of(recordings.begin(), recordings.end(), [&name](const QString &recording) {
            return name.startsWith(recording + u'.');
        });
        if (!sideFile && !name.endsWith(QStringLiteral(".ronnyrec"))) {
            sessions << readSession(dir.filePath(name));
        }
    }
    return sessions;
}

} // namespace ronny::widgets
