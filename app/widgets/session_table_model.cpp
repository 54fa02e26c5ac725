#include "widgets/session_table_model.hpp"

#include <QFileInfo>
#include <QLocale>

#include "widgets/replay_controls.hpp"

namespace ronny::widgets {

QString noteSummary(const QString &note)
{
    const QString trimmed = note.trimmed();
    const qsizetype end = trimmed.indexOf(u'\n');
    return end < 0 ? trimmed : trimmed.left(end).trimmed() + QStringLiteral(" \u2026");
}

SessionTableModel::SessionTableModel(QObject *parent) : QAbstractTableModel(parent) {}

int SessionTableModel::rowCount(const QModelIndex &parent) const
{
    return parent.isValid() ? 0 : static_cast<int>(sessions_.size());
}

int SessionTableModel::columnCount(const QModelIndex &parent) const { return parent.isValid() ? 0 : ColumnCount; }

int SessionTableModel::rowOf(const QString &path) const
{
    for (int row = 0; row < sessions_.size(); ++row) {
        if (sessions_[row].path == path) {
            return row;
        }
    }
    return -1;
}

const SessionInfo *SessionTableModel::sessionAt(int row) const
{
    return row >= 0 && row < sessions_.size() ? &sessions_[row] : nullptr;
}

bool SessionTableModel::isCurrent(const QString &path) const
{
    return !current_.isEmpty() && QFileInfo(path) == QFileInfo(current_);
}

// Rows of files gone go, new files come in where they belong, rows of the
// same file stay and change in place.
void SessionTableModel::setSessions(const QList<SessionInfo> &sessions)
{
    QHash<QString, int> wanted;
    for (int i = 0; i < sessions.size(); ++i) {
        wanted.insert(sessions[i].path, i);
    }
    for (int row = static_cast<int>(sessions_.size()) - 1; row >= 0; --row) {
        if (!wanted.contains(sessions_[row].path)) {
            beginRemoveRows({}, row, row);
            sessions_.removeAt(row);
            endRemoveRows();
        }
    }
    for (int i = 0; i < sessions.size(); ++i) {
        const int row = rowOf(sessions[i].path);
        if (row == i) {
            updateSession(sessions[i]);
        } else if (row > i) {
            beginMoveRows({}, row, row, {}, i);
            sessions_.move(row, i);
            endMoveRows();
            updateSession(sessions[i]);
        } else {
            beginInsertRows({}, i, i);
            sessions_.insert(i, sessions[i]);
            endInsertRows();
        }
    }
}

bool SessionTableModel::updateSession(const SessionInfo &session)
{
    const int row = rowOf(session.path);
    if (row < 0) {
        return false;
    }
    if (!sessions_[row].sameAs(session)) {
        sessions_[row] = session;
        emit dataChanged(index(row, 0), index(row, ColumnCount - 1));
    }
    return true;
}

void SessionTableModel::setCurrentRecording(const QString &path)
{
    const QString before = current_;
    current_ = path;
    for (const QString &changed : {before, path}) {
        const int row = rowOf(QFileInfo(changed).absoluteFilePath());
        if (row >= 0) {
            emit dataChanged(index(row, 0), index(row, ColumnCount - 1));
        }
    }
}

void SessionTableModel::setResult(const QString &path, const QString &text, const QString &explanation)
{
    results_.insert(path, ResultText{text, explanation});
    const int row = rowOf(path);
    if (row >= 0) {
        emit dataChanged(index(row, Result), index(row, Result));
    }
}

QString SessionTableModel::text(int row, Column column) const
{
    const SessionInfo *session = sessionAt(row);
    if (!session) {
        return {};
    }
    switch (column) {
    case Started: {
        QString started = session->started.isEmpty() ? tr("(not a recording)") : session->started;
        if (isCurrent(session->path)) {
            started = tr("%1 (recording)").arg(started);
        } else if (session->sample) {
            started = tr("%1 (sample)").arg(started);
        }
        return started;
    }
    case Length:
        return session->header ? ReplayControls::clockText(static_cast<uint64_t>(session->durationSeconds * 1e6)) : QString();
    case Size:
        return QLocale().formattedDataSize(session->sizeBytes);
    case Link:
        return session->linkText();
    case Result:
        if (isCurrent(session->path)) {
            return tr("(recording)");
        }
        return results_.value(session->path).text;
    case Note:
        return session->noteProblem.isEmpty() ? noteSummary(session->note) : tr("(note not shown)");
    case Damage:
        return session->problem.isEmpty() ? (session->header ? tr("none") : QString()) : session->problem;
    case File:
        return QFileInfo(session->path).fileName();
    case ColumnCount:
        break;
    }
    return {};
}

QString SessionTableModel::toolTip(int row, Column column) const
{
    const SessionInfo &session = sessions_[row];
    switch (column) {
    case Note:
        if (!session.noteProblem.isEmpty()) {
            return session.noteProblem;
        }
        if (session.sample) {
            return tr("A sample that comes with the station: it has no note.");
        }
        return session.note.isEmpty() ? tr("No note yet: double-click or press F2 to write one.")
                                      : session.note.left(2000);
    case Result: {
        const QString explanation = results_.value(session.path).explanation;
        return explanation.isEmpty() ? text(row, column) : text(row, column) + QStringLiteral("\n\n") + explanation;
    }
    case File:
        return session.path;
    default:
        return text(row, column);
    }
}

QVariant SessionTableModel::data(const QModelIndex &index, int role) const
{
    if (!index.isValid() || index.row() >= sessions_.size()) {
        return {};
    }
    const auto column = static_cast<Column>(index.column());
    switch (role) {
    case Qt::DisplayRole:
        return text(index.row(), column);
    case Qt::EditRole:
        return column == Note ? sessions_[index.row()].note : text(index.row(), column);
    case Qt::ToolTipRole:
        return toolTip(index.row(), column);
    case PathRole:
        return sessions_[index.row()].path;
    default:
        return {};
    }
}

QVariant SessionTableModel::headerData(int section, Qt::Orientation orientation, int role) const
{
    if (orientation != Qt::Horizontal || (role != Qt::DisplayRole && role != Qt::ToolTipRole)) {
        return {};
    }
    static const char *const names[ColumnCount] = {
        QT_TR_NOOP("started"), QT_TR_NOOP("length"), QT_TR_NOOP("size"),   QT_TR_NOOP("link"),
        QT_TR_NOOP("result"),  QT_TR_NOOP("note"),   QT_TR_NOOP("damage"), QT_TR_NOOP("file")};
    if (section < 0 || section >= ColumnCount) {
        return {};
    }
    if (role == Qt::ToolTipRole) {
        switch (section) {
        case Result:
            return tr("How the session ended, its score and the regulator settings in force");
        case Note:
            return tr("Your note, kept beside the recording: double-click or F2 to edit");
        default:
            return tr(names[section]);
        }
    }
    return tr(names[section]);
}

Qt::ItemFlags SessionTableModel::flags(const QModelIndex &index) const
{
    Qt::ItemFlags flags = QAbstractTableModel::flags(index);
    const SessionInfo *session = sessionAt(index.row());
    if (session && index.column() == Note && !session->sample && session->noteProblem.isEmpty()) {
        flags |= Qt::ItemIsEditable;
    }
    return flags;
}

bool SessionTableModel::setData(const QModelIndex &index, const QVariant &value, int role)
{
    const SessionInfo *session = sessionAt(index.row());
    if (!session || index.column() != Note || role != Qt::EditRole) {
        return false;
    }
    const QString note = value.toString();
    if (note != session->note) {
        emit noteEdited(session->path, note);
    }
    return true;
}

} // namespace ronny::widgets
