// Which protocol log rows the inspector shows: by direction, by any set of
// message types at once, and by text found in the header, type or fields.
// Sits on a model whose rows are the log's rows one for one.
#ifndef RONNY_WIDGETS_INSPECTOR_FILTER_HPP
#define RONNY_WIDGETS_INSPECTOR_FILTER_HPP

#include <QSet>
#include <QSortFilterProxyModel>
#include <QString>

#include "model/protocol_log.hpp"

namespace ronny::widgets {

enum class DirectionFilter { Both, ToRobot, FromRobot };

class InspectorFilter : public QSortFilterProxyModel {
    Q_OBJECT
public:
    explicit InspectorFilter(const model::ProtocolLog &log, QObject *parent = nullptr);

    void setDirection(DirectionFilter direction);
    // Rows of these types only; an empty set shows every type.
    void setTypes(const QSet<QString> &types);
    // Rows whose header, type or fields contain the text (any case).
    void setText(const QString &text);

    DirectionFilter direction() const { return direction_; }
    const QSet<QString> &types() const { return types_; }
    const QString &text() const { return text_; }

protected:
    bool filterAcceptsRow(int sourceRow, const QModelIndex &sourceParent) const override;

private:
    const model::ProtocolLog &log_;
    DirectionFilter direction_ = DirectionFilter::Both;
    QSet<QString> types_;
    QString text_;
};

} // namespace ronny::widgets

#endif
