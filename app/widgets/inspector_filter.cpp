#include "widgets/inspector_filter.hpp"

namespace ronny::widgets {

InspectorFilter::InspectorFilter(const model::ProtocolLog &log, QObject *parent)
    : QSortFilterProxyModel(parent), log_(log)
{
}

void InspectorFilter::setDirection(DirectionFilter direction)
{
    if (direction != direction_) {
        direction_ = direction;
        invalidateRowsFilter();
    }
}

void InspectorFilter::setTypes(const QSet<QString> &types)
{
    if (types != types_) {
        types_ = types;
        invalidateRowsFilter();
    }
}

void InspectorFilter::setText(const QString &text)
{
    if (text != text_) {
        text_ = text;
        invalidateRowsFilter();
    }
}

bool InspectorFilter::filterAcceptsRow(int sourceRow, const QModelIndex &) const
{
    const recording::TimedEvent &entry = log_.entry(sourceRow);
    if (direction_ == DirectionFilter::ToRobot && entry.direction != recording::Direction::Sent) {
        return false;
    }
    if (direction_ == DirectionFilter::FromRobot && entry.direction != recording::Direction::Received) {
        return false;
    }
    if (!types_.isEmpty() && !types_.contains(model::ProtocolLog::typeOf(entry.event))) {
        return false;
    }
    if (text_.isEmpty()) {
        return true;
    }
    for (int column : {model::ProtocolLog::HeaderColumn, model::ProtocolLog::TypeColumn,
                       model::ProtocolLog::FieldsColumn}) {
        if (log_.data(log_.index(sourceRow, column), Qt::DisplayRole).toString().contains(text_, Qt::CaseInsensitive)) {
            return true;
        }
    }
    return false;
}

} // namespace ronny::widgets
