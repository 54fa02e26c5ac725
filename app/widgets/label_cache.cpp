#include "widgets/label_cache.hpp"

#include <QPainter>
#include <QTransform>

namespace ronny::widgets {

const QStaticText &LabelCache::prepared(const QString &text, const QFont &font)
{
    if (font != font_ || labels_.size() >= kMaxLabels) {
        labels_.clear();
        font_ = font;
    }
    auto found = labels_.find(text);
    if (found == labels_.end()) {
        QStaticText label(text);
        label.setTextFormat(Qt::PlainText);
        label.setPerformanceHint(QStaticText::AggressiveCaching);
        label.prepare(QTransform(), font);
        found = labels_.insert(text, label);
    }
    return *found;
}

void LabelCache::draw(QPainter &painter, const QRectF &box, Qt::Alignment alignment, const QString &text)
{
    const QStaticText &label = prepared(text, painter.font());
    const QSizeF size = label.size();
    double x = box.left();
    if (alignment & Qt::AlignRight) {
        x = box.right() - size.width();
    } else if (alignment & Qt::AlignHCenter) {
        x = box.center().x() - size.width() / 2.0;
    }
    const double y = (alignment & Qt::AlignVCenter) ? box.center().y() - size.height() / 2.0 : box.top();
    painter.drawStaticText(QPointF(x, y), label);
}

} // namespace ronny::widgets
