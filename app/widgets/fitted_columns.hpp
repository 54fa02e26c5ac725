// Keeps a table's columns inside its width: each column asks for its widest
// text (capped), and when they do not all fit, the wide ones give way first,
// down to a few characters each; the view elides what no longer fits and
// every cell's tooltip holds its whole text. Refitted when the table is
// resized or its rows change, so no column ever hides beyond the right edge
// on a laptop's screen.
#ifndef RONNY_WIDGETS_FITTED_COLUMNS_HPP
#define RONNY_WIDGETS_FITTED_COLUMNS_HPP

#include <QObject>
#include <QTableView>
#include <QTimer>
#include <QVector>

namespace ronny::widgets {

// The widths that fit `available`: `wanted` when they all fit (the rest
// added to the last column), else each column above its minimum shrunk in
// proportion to how far above it it is, never below `minimum`.
QVector<int> fittedWidths(const QVector<int> &wanted, const QVector<int> &minimum, int available);

class FittedColumns : public QObject {
    Q_OBJECT
public:
    // `minimumChars`: the characters each column keeps at least (one entry per column).
    FittedColumns(QTableView *view, QVector<int> minimumChars);

    // Fits now (the view's resizes and model changes fit on their own).
    void fit();

protected:
    bool eventFilter(QObject *watched, QEvent *event) override;

private:
    int wantedWidth(int column) const;

    QTableView *view_;
    QObject *viewport_;
    QVector<int> minimumChars_;
    QTimer pending_;
};

} // namespace ronny::widgets

#endif
