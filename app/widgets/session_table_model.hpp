// The session list's rows: one per file, keyed by its path. A new reading
// of the folder is merged row by row (rows of files gone are removed, new
// files inserted where they belong, changed rows updated in place), never
// reset, so the selection, the current row and an open note editor stay
// with their recording, not with a row number, through every change.
#ifndef RONNY_WIDGETS_SESSION_TABLE_MODEL_HPP
#define RONNY_WIDGETS_SESSION_TABLE_MODEL_HPP

#include <QAbstractTableModel>
#include <QHash>
#include <QList>

#include "widgets/session_info.hpp"

namespace ronny::widgets {

class SessionTableModel : public QAbstractTableModel {
    Q_OBJECT
public:
    enum Column { Started, Length, Size, Link, Result, Note, Damage, File, ColumnCount };
    // The path of a row's file, for any column.
    static constexpr int PathRole = Qt::UserRole;

    explicit SessionTableModel(QObject *parent = nullptr);

    // The folder as read now (newest first, the samples after).
    void setSessions(const QList<SessionInfo> &sessions);
    // One file as read now; false when it is not listed.
    bool updateSession(const SessionInfo &session);
    // The file being written (marked, and its note editable all the same).
    void setCurrentRecording(const QString &path);
    // The result column's text of a file (result of the whole-file reading).
    void setResult(const QString &path, const QString &text, const QString &explanation);

    const QList<SessionInfo> &sessions() const { return sessions_; }
    int rowOf(const QString &path) const;
    const SessionInfo *sessionAt(int row) const;
    bool isCurrent(const QString &path) const;

    int rowCount(const QModelIndex &parent = {}) const override;
    int columnCount(const QModelIndex &parent = {}) const override;
    QVariant data(const QModelIndex &index, int role = Qt::DisplayRole) const override;
    QVariant headerData(int section, Qt::Orientation orientation, int role = Qt::DisplayRole) const override;
    Qt::ItemFlags flags(const QModelIndex &index) const override;
    // Editing a note asks for it to be stored (noteEdited); the row shows
    // it once it is (updateSession).
    bool setData(const QModelIndex &index, const QVariant &value, int role = Qt::EditRole) override;

    // A cell's whole text (what the view may show elided).
    QString text(int row, Column column) const;

signals:
    void noteEdited(const QString &path, const QString &note);

private:
    struct ResultText {
        QString text;
        QString explanation;
    };
    QString toolTip(int row, Column column) const;

    QList<SessionInfo> sessions_;
    QHash<QString, ResultText> results_;
    QString current_;
};

// A note in one line: its first line, "…" when there is more.
QString noteSummary(const QString &note);

} // namespace ronny::widgets

#endif
