// The protocol inspector's list: every decoded message and decoder error of
// the session with its time and direction, newest last. One row per event;
// columns time, direction, header, type, fields. IsErrorRole tells the
// views which rows are decoder errors (they choose how to show them).
// It keeps at most kMaxRows rows (the oldest go first, in bulk).
#ifndef RONNY_MODEL_PROTOCOL_LOG_HPP
#define RONNY_MODEL_PROTOCOL_LOG_HPP

#include <QAbstractTableModel>
#include <QByteArray>
#include <deque>
#include <map>
#include <vector>

#include "protocol/ronny_message.hpp"
#include "recording/timed_event.hpp"

namespace ronny::model {

class ProtocolLog : public QAbstractTableModel {
    Q_OBJECT
public:
    enum Column { TimeColumn, DirectionColumn, HeaderColumn, TypeColumn, FieldsColumn, ColumnCount };
    // data() for this role: true on the rows of decoder errors.
    enum Role {
        IsErrorRole = Qt::UserRole + 1,
        // Why the row's frame is suspect (PlausibilityCheck); empty when it is not.
        SuspectRole
    };
    // The type column's text of every decoder error, for filtering.
    static QString errorType();
    static constexpr int kMaxRows = 200000;

    explicit ProtocolLog(QObject *parent = nullptr);

    // Appends events of either direction, each with its session time.
    void add(std::vector<recording::TimedEvent> entries);
    void clear();
    // Marks a row (just added) as a suspect frame, with the reason.
    void markSuspect(int row, const QString &reason);
    QString suspectReason(int row) const;

    const recording::TimedEvent &entry(int row) const { return entries_[static_cast<std::size_t>(row)]; }
    // "position", "drive_forward", or errorType().
    static QString typeOf(const ronny::Event &event);
    // The raw bytes of a row as hex: "b0 00 8c ...".
    QString hexOf(int row) const;

    int rowCount(const QModelIndex &parent = {}) const override;
    int columnCount(const QModelIndex &parent = {}) const override;
    QVariant data(const QModelIndex &index, int role) const override;
    QVariant headerData(int section, Qt::Orientation orientation, int role) const override;

private:
    QString text(const recording::TimedEvent &entry, int column) const;
    QString rowText(int row, int column) const;

    // A deque: rows come at the back and go from the front, neither moves
    // the others (a vector moved the 180,000 rows kept on each trim, and
    // all of them whenever it grew).
    std::deque<recording::TimedEvent> entries_;
    // Suspect rows by their number since the log began (rows dropped
    // from the front do not renumber them), with the reason.
    std::map<qint64, QString> suspects_;
    qint64 dropped_ = 0;
};

} // namespace ronny::model

#endif
