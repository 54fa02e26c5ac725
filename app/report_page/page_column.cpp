#include "report_page/page_column.hpp"

#include <QFontMetricsF>
#include <QPainter>

namespace ronny::report_page {

QFont pageFont(int pixels, bool bold)
{
    QFont font(QStringLiteral("DejaVu Sans"));
    font.setStyleHint(QFont::SansSerif);
    font.setPixelSize(pixels);
    font.setBold(bold);
    return font;
}

PageColumn::PageColumn(QPainter &painter, const QRectF &box) : painter_(painter), box_(box), top_(box.top()) {}

bool PageColumn::add(const QString &text, const QFont &font, double gap, const QColor &colour)
{
    const QFontMetricsF metrics(font, painter_.device());
    const int flags = Qt::AlignLeft | Qt::AlignTop | Qt::TextWordWrap;
    const QRectF needed = metrics.boundingRect(QRectF(box_.left(), top_, box_.width(), 1e6), flags, text);
    // A word longer than the column cannot be wrapped: it would be cut at
    // the column's right edge.
    if (top_ + needed.height() > box_.bottom() + 0.5 || needed.width() > box_.width() + 0.5) {
        ++cut_;
        return false;
    }
    painter_.setFont(font);
    painter_.setPen(colour);
    painter_.drawText(QRectF(box_.left(), top_, box_.width(), needed.height()), flags, text);
    top_ += needed.height() + gap;
    return true;
}

int drawFitted(QPainter &painter, const QRectF &box, int flags, const QString &text, QFont font)
{
    const int full = font.pixelSize();
    for (int pixels = full; pixels >= full * 7 / 10; --pixels) {
        font.setPixelSize(pixels);
        const QFontMetricsF metrics(font, painter.device());
        if (metrics.horizontalAdvance(text) <= box.width() && metrics.height() <= box.height() + 0.5) {
            painter.setFont(font);
            painter.drawText(box, flags, text);
            return 0;
        }
    }
    painter.setFont(font);
    const QFontMetricsF metrics(font, painter.device());
    painter.drawText(box, flags, metrics.elidedText(text, Qt::ElideMiddle, box.width()));
    return 1;
}

} // namespace ronny::report_page
