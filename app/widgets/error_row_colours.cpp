#include "widgets/error_row_colours.hpp"

#include <QBrush>
#include <QColor>

#include "model/protocol_log.hpp"

namespace ronny::widgets {

QVariant ErrorRowColours::data(const QModelIndex &index, int role) const
{
    if (role == Qt::ForegroundRole || role == Qt::BackgroundRole) {
        if (QIdentityProxyModel::data(index, model::ProtocolLog::IsErrorRole).toBool()) {
            return role == Qt::ForegroundRole ? QBrush(QColor(0xb0, 0x00, 0x00)) : QBrush(QColor(0xff, 0xe4, 0xe4));
        }
        if (!QIdentityProxyModel::data(index, model::ProtocolLog::SuspectRole).toString().isEmpty()) {
            return role == Qt::ForegroundRole ? QBrush(QColor(0x80, 0x50, 0x00)) : QBrush(QColor(0xff, 0xf0, 0xc8));
        }
        return {};
    }
    return QIdentityProxyModel::data(index, role);
}

} // namespace ronny::widgets
