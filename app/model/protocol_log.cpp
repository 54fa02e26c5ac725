#include "model/protocol_log.hpp"

#include <QLocale>

#include "protocol/ronny_message_json.hpp"

namespace ronny::model {

ProtocolLog::ProtocolLog(QObject *parent) : QAbstractTableModel(parent) {}

QString ProtocolLog::errorType() { return tr("error"); }

QString ProtocolLog::typeOf(const ronny::Event &event)
{
    return event.isError ? errorType() : QString::fromStdString(ronny::nameOf(event.message));
}

void ProtocolLog::add(std::vector<recording::TimedEvent> entries)
{
    if (entries.empty()) {
        return;
    }
    const auto excess = static_cast<long long>(entries_.size() + entries.size()) - kMaxRows;
    if (excess > 0) {
        // Drop a tenth more than needed, so trimming is rare.
        const int drop = static_cast<int>(std::min<long long>(static_cast<long long>(entries_.size()), excess + kMaxRows / 10));
        beginRemoveRows({}, 0, drop - 1);
        entries_.erase(entries_.begin(), entries_.begin() + drop);
        dropped_ += drop;
        suspects_.erase(suspects_.begin(), suspects_.lower_bound(dropped_));
        endRemoveRows();
    }
    const int first = static_cast<int>(entries_.size());
    beginInsertRows({}, first, first + static_cast<int>(entries.size()) - 1);
    for (recording::TimedEvent &entry : entries) {
        entries_.push_back(std::move(entry));
    }
    endInsertRows();
}

void ProtocolLog::clear()
{
    beginResetModel();
    entries_.clear();
    suspects_.clear();
    dropped_ = 0;
    endResetModel();
}

void ProtocolLog::markSuspect(int row, const QString &reason)
{
    suspects_[dropped_ + row] = reason;
    emit dataChanged(index(row, 0), index(row, ColumnCount - 1));
}

QString ProtocolLog::suspectReason(int row) const
{
    const auto it = suspects_.find(dropped_ + row);
    return it == suspects_.end() ? QString() : it->second;
}

QString ProtocolLog::hexOf(int row) const
{
    const auto &frame = entry(row).event.frame;
    return QByteArray(reinterpret_cast<const char *>(frame.data()), static_cast<qsizetype>(frame.size()))
        .toHex(' ');
}

int ProtocolLog::rowCount(const QModelIndex &parent) const
{
    return parent.isValid() ? 0 : static_cast<int>(entries_.size());
}

int ProtocolLog::columnCount(const QModelIndex &parent) const { return parent.isValid() ? 0 : ColumnCount; }

QString ProtocolLog::text(const recording::TimedEvent &entry, int column) const
{
    const ronny::Event &event = entry.event;
    switch (column) {
    case TimeColumn:
        return QLocale().toString(static_cast<double>(entry.timeUs) / 1e6, 'f', 3);
    case DirectionColumn:
        return QString::fromLatin1(recording::directionName(entry.direction));
    case HeaderColumn:
        return QStringLiteral("0x%1").arg(event.header, 2, 16, QLatin1Char('0'));
    case TypeColumn:
        return typeOf(event);
    case FieldsColumn: {
        if (event.isError) {
            return QString::fromLatin1(ronny_error_name(event.error));
        }
        auto fields = ronny::fieldsToJson(event.message);
        fields.erase("type");
        return fields.empty() ? QString() : QString::fromStdString(fields.dump());
    }
    default:
        return {};
    }
}

QString ProtocolLog::rowText(int row, int column) const
{
    const QString shown = text(entry(row), column);
    if (column != FieldsColumn || suspects_.empty()) {
        return shown;
    }
    const QString reason = suspectReason(row);
    return reason.isEmpty() ? shown : tr("%1  suspect: %2").arg(shown, reason);
}

QVariant ProtocolLog::data(const QModelIndex &index, int role) const
{
    if (!index.isValid() || index.row() >= rowCount()) {
        return {};
    }
    const recording::TimedEvent &entry = this->entry(index.row());
    if (role == Qt::DisplayRole) {
        return rowText(index.row(), index.column());
    }
    if (role == IsErrorRole) {
        return entry.event.isError;
    }
    if (role == SuspectRole) {
        return suspectReason(index.row());
    }
    return {};
}

QVariant ProtocolLog::headerData(int section, Qt::Orientation orientation, int role) const
{
    if (orientation != Qt::Horizontal || role != Qt::DisplayRole) {
        return {};
    }
    switch (section) {
    case TimeColumn:
        return tr("time (s)");
    case DirectionColumn:
        return tr("dir");
    case HeaderColumn:
        return tr("header");
    case TypeColumn:
        return tr("type");
    case FieldsColumn:
        return tr("fields");
    default:
        return {};
    }
}

} // namespace ronny::model
