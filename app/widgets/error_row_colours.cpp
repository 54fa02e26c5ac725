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
    if (role != Qt::ForegroundRole && role != Qt::BackgroundRole) {
        return QIdentityProxyModel::data(index, role);
    }
    const bool dark = isDarkPalette(QGuiApplication::palette());
    const bool foreground = role == Qt::ForegroundRole;
    if (QIdentityProxyModel::data(index, model::ProtocolLog::IsErrorRole).toBool()) {
        // Dark red on light red, or light red on dark red on a dark desktop.
        if (dark) {
            return foreground ? QBrush(QColor(0xff, 0xb4, 0xb4)) : QBrush(QColor(0x5a, 0x14, 0x14));
        }
        return foreground ? QBrush(QColor(0xb0, 0x00, 0x00)) : QBrush(QColor(0xff, 0xe4, 0xe4));
    }
    if (!QIdentityProxyModel::data(index, model::ProtocolLog::SuspectRole).toString().isEmpty()) {
        // Brown on light amber, or amber on dark brown.
        if (dark) {
            return foreground ? QBrush(QColor(0xff, 0xd8, 0x90)) : QBrush(QColor(0x50, 0x38, 0x10));
        }
        return foreground ? QBrush(QColor(0x80, 0x50, 0x00)) : QBrush(QColor(0xff, 0xf0, 0xc8));
    }
    return {};
}

} // namespace ronny::widgets
