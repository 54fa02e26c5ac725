// The protocol inspector's list: every decoded message and decoder error of
// the session with its time and direction, newest last. One row per event;
// columns time, direction, header, type, fields. Errors are drawn in red.
// It keeps at most kMaxRows rows (the oldest go first, in bulk). Built into
// ronny_station_ui: the error colours need QtGui.
#ifndef RONNY_MODEL_PROTOCOL_LOG_HPP
#define RONNY_MODEL_PROTOCOL_LOG_HPP

#include <QAbstractTableModel>
#include <QByteArray>
#include <vector>

#include "ronny_message.hpp"

namespace ronny::station {

class ProtocolLog : public QAbstractTableModel {
    Q_OBJECT
public:
    enum Column { TimeColumn, DirectionColumn, HeaderColumn, TypeColumn, FieldsColumn, ColumnCount };
    // The type column's text of every decoder error, for filtering.
    static QString errorType();
    static constexpr int kMaxRows = 200000;

    struct Entry {
        double seconds = 0;
        bool sent = false; // station -> robot
        ronny::Event event;
    };

    explicit ProtocolLog(QObject *parent = nullptr);

    void add(std::vector<Entry> entries);
    void clear();

    const Entry &entry(int row) const { return entries_[static_cast<std::size_t>(row)]; }
    // "position", "drive_forward", or errorType().
    static QString typeOf(const ronny::Event &event);
    // The raw bytes of a row as hex: "b0 00 8c ...".
    QString hexOf(int row) const;

    int rowCount(const QModelIndex &parent = {}) const override;
    int columnCount(const QModelIndex &parent = {}) const override;
    QVariant data(const QModelIndex &index, int role) const override;
    QVariant headerData(int section, Qt::Orientation orientation, int role) const override;

private:
    QString text(const Entry &entry, int column) const;

    std::vector<Entry> entries_;
};

} // namespace ronny::station

#endif
