#include "widgets/error_row_colours.hpp"

#include <QBrush>
#include <QColor>
#include <QGuiApplication>
#include <QPalette>

#include "model/protocol_log.hpp"
#include "widgets/palette_colours.hpp"

namespace ronny::widgets {

QVariant ErrorRowColours::data(const QModelIndex &index, int role) const
{
    if (role == Qt::ForegroundRole || role == Qt::BackgroundRole) {
        if (!QIdentityProxyModel::data(index, model::ProtocolLog::IsErrorRole).toBool()) {
            return {};
        }
        // Dark red on light red, or light red on dark red on a dark desktop.
        if (isDarkPalette(QGuiApplication::palette())) {
            return role == Qt::ForegroundRole ? QBrush(QColor(0xff, 0xb4, 0xb4)) : QBrush(QColor(0x5a, 0x14, 0x14));
        }
        return role == Qt::ForegroundRole ? QBrush(QColor(0xb0, 0x00, 0x00)) : QBrush(QColor(0xff, 0xe4, 0xe4));
    }
    return QIdentityProxyModel::data(index, role);
}

} // namespace ronny::widgets
