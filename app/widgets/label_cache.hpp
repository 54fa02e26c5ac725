// Short labels drawn again and again (a plot's tick labels) keep their text
// layout between repaints: laying text out and shaping it costs far more than
// drawing the glyphs, and a scrolling plot redraws the same few labels many
// times a second.
#ifndef RONNY_WIDGETS_LABEL_CACHE_HPP
#define RONNY_WIDGETS_LABEL_CACHE_HPP

#include <QFont>
#include <QHash>
#include <QRectF>
#include <QStaticText>
#include <QString>

class QPainter;

namespace ronny::widgets {

class LabelCache {
public:
    // Draws one line of `text` with the painter's font and pen inside `box`,
    // placed by `alignment` (left, right or horizontal centre; top or
    // vertical centre), as QPainter::drawText would.
    void draw(QPainter &painter, const QRectF &box, Qt::Alignment alignment, const QString &text);

    int size() const { return static_cast<int>(labels_.size()); }

    // More distinct labels than this start the cache afresh: it never grows
    // without bound, whatever a long session shows.
    static constexpr int kMaxLabels = 256;

private:
    const QStaticText &prepared(const QString &text, const QFont &font);

    QHash<QString, QStaticText> labels_;
    QFont font_;
};

} // namespace ronny::widgets

#endif
