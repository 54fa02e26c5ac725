// Text on the report page, never cut: a column of lines, each wrapped at
// word boundaries to the column's width, one under the other; a line that
// would run past the column's bottom is not drawn but counted (cut()), so
// that a test can require that everything was shown. A single-line text in
// a fixed box (drawFitted) gets a smaller font until it fits, and is
// counted as cut only when it does not fit at the smallest.
#ifndef RONNY_REPORT_PAGE_PAGE_COLUMN_HPP
#define RONNY_REPORT_PAGE_PAGE_COLUMN_HPP

#include <QColor>
#include <QFont>
#include <QRectF>
#include <QString>

class QPainter;

namespace ronny::report_page {

// The page's one typeface, in pixels of the page.
QFont pageFont(int pixels, bool bold = false);

class PageColumn {
public:
    PageColumn(QPainter &painter, const QRectF &box);

    // One line (wrapped when longer than the column is wide) in `font`,
    // then `gap` pixels; false when it did not fit below what came before.
    bool add(const QString &text, const QFont &font, double gap = 6, const QColor &colour = Qt::black);
    // How far down the column the next line would begin.
    double nextTop() const { return top_; }
    int cut() const { return cut_; }

private:
    QPainter &painter_;
    QRectF box_;
    double top_;
    int cut_ = 0;
};

// Draws one line in `box`, the font made smaller (down to 70 %) until it
// fits; returns 1 when even that is too wide (then it is drawn elided).
int drawFitted(QPainter &painter, const QRectF &box, int flags, const QString &text, QFont font);

} // namespace ronny::report_page

#endif
