// Keeps a table's columns inside its width: each column asks for its widest
// text (capped, and laid out on two lines where it has spaces), and when
// they do not all fit, the widest give way first, down to a few characters
// each, so short columns (a length, a size) stay whole; the view elides what
// no longer fits and every cell's tooltip holds its whole text. Refitted
// when the table is resized or its rows change, so no column ever hides
// beyond the right edge on a laptop's screen.
#ifndef RONNY_WIDGETS_FITTED_COLUMNS_HPP
#define RONNY_WIDGETS_FITTED_COLUMNS_HPP

#include <QObject>
#include <QTableView>
#include <QTimer>
#include <QVector>

namespace ronny::widgets {

// The widths that fit `available`: `wanted` when they all fit (the room
// left over given to column `stretch`), else every column capped at one
// width, the largest that fits, never below its `minimum`.
QVector<int> fittedWidths(const QVector<int> &wanted, const QVector<int> &minimum, int available, int stretch);

// The width a text needs on two lines, broken at the space nearest its middle.
int twoLineWidth(const QFontMetrics &metrics, const QString &text);

class FittedColumns : public QObject {
    Q_OBJECT
public:
    // Rows two lines high, texts wrapped at spaces; `minimumChars`: the
    // characters each column keeps at least; `stretch`: the column that
    // takes the room left over.
    FittedColumns(QTableView *view, QVector<int> minimumChars, int stretch);

    // Fits now (the view's resizes and model changes fit on their own).
    void fit();

protected:
    bool eventFilter(QObject *watched, QEvent *event) override;

private:
    int wantedWidth(int column) const;

    QTableView *view_;
    QObject *viewport_;
    QVector<int> minimumChars_;
    int stretch_;
    QTimer pending_;
};

} // namespace ronny::widgets

#endif
