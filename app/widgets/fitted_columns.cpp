#include "widgets/fitted_columns.hpp"

#include <QEvent>
#include <QHeaderView>
#include <algorithm>
#include <numeric>

namespace ronny::widgets {

namespace {
// No column asks for more than this: a long damage report or note is read
// in its tooltip.
constexpr int kMaxWantedPx = 360;
// Room around a cell's text (the view's margins).
constexpr int kCellPaddingPx = 14;
} // namespace

QVector<int> fittedWidths(const QVector<int> &wanted, const QVector<int> &minimum, int available, int stretch)
{
    QVector<int> widths = wanted;
    const int total = std::accumulate(wanted.begin(), wanted.end(), 0);
    if (total <= available) {
        if (stretch >= 0 && stretch < widths.size()) {
            widths[stretch] += available - total;
        }
        return widths;
    }
    const auto capped = [&](int cap) {
        int sum = 0;
        for (int i = 0; i < wanted.size(); ++i) {
            sum += std::max(minimum[i], std::min(wanted[i], cap));
        }
        return sum;
    };
    // The largest cap that fits, by halving (the sum grows with the cap).
    int low = 0;
    int high = *std::max_element(wanted.begin(), wanted.end());
    while (low < high) {
        const int middle = (low + high + 1) / 2;
        if (capped(middle) <= available) {
            low = middle;
        } else {
            high = middle - 1;
        }
    }
    for (int i = 0; i < widths.size(); ++i) {
        widths[i] = std::max(minimum[i], std::min(wanted[i], low));
    }
    return widths;
}

int twoLineWidth(const QFontMetrics &metrics, const QString &text)
{
    const int whole = metrics.horizontalAdvance(text);
    int best = whole;
    for (qsizetype at = text.indexOf(u' '); at >= 0; at = text.indexOf(u' ', at + 1)) {
        best = std::min(best, std::max(metrics.horizontalAdvance(text.left(at)), metrics.horizontalAdvance(text.mid(at + 1))));
    }
    return best;
}

FittedColumns::FittedColumns(QTableView *view, QVector<int> minimumChars, int stretch)
    : QObject(view), view_(view), viewport_(view->viewport()), minimumChars_(std::move(minimumChars)), stretch_(stretch)
{
    view_->horizontalHeader()->setStretchLastSection(false);
    view_->horizontalHeader()->setSectionResizeMode(QHeaderView::Interactive);
    view_->horizontalHeader()->setTextElideMode(Qt::ElideRight);
    view_->setTextElideMode(Qt::ElideRight);
    view_->setWordWrap(true); // the last line is elided
    view_->verticalHeader()->setSectionResizeMode(QHeaderView::Fixed);
    view_->verticalHeader()->setDefaultSectionSize(view_->fontMetrics().lineSpacing() * 2 + 8);
    viewport_->installEventFilter(this);
    pending_.setSingleShot(true);
    pending_.setInterval(0);
    connect(&pending_, &QTimer::timeout, this, &FittedColumns::fit);
    if (QAbstractItemModel *model = view_->model()) {
        for (const auto signal : {&QAbstractItemModel::rowsInserted, &QAbstractItemModel::rowsRemoved}) {
            connect(model, signal, &pending_, qOverload<>(&QTimer::start));
        }
        connect(model, &QAbstractItemModel::dataChanged, &pending_, qOverload<>(&QTimer::start));
        connect(model, &QAbstractItemModel::modelReset, &pending_, qOverload<>(&QTimer::start));
    }
}

bool FittedColumns::eventFilter(QObject *watched, QEvent *event)
{
    // Compared by address: the view may be half destroyed when its viewport's
    // last events come.
    if (watched == viewport_ && event->type() == QEvent::Resize) {
        pending_.start();
    }
    return QObject::eventFilter(watched, event);
}

int FittedColumns::wantedWidth(int column) const
{
    const QAbstractItemModel *model = view_->model();
    const QFontMetrics metrics = view_->fontMetrics();
    int widest = view_->horizontalHeader()->fontMetrics().horizontalAdvance(
                     model->headerData(column, Qt::Horizontal).toString()) + kCellPaddingPx + 6;
    for (int row = 0; row < model->rowCount(); ++row) {
        const QString text = model->index(row, column).data().toString();
        widest = std::max(widest, twoLineWidth(metrics, text) + kCellPaddingPx);
        if (widest >= kMaxWantedPx) {
            return kMaxWantedPx;
        }
    }
    return widest;
}

void FittedColumns::fit()
{
    const QAbstractItemModel *model = view_->model();
    if (!model) {
        return;
    }
    const int columns = model->columnCount();
    QVector<int> wanted(columns);
    QVector<int> minimum(columns);
    const int charWidth = view_->fontMetrics().averageCharWidth();
    for (int column = 0; column < columns; ++column) {
        wanted[column] = wantedWidth(column);
        minimum[column] = std::min(wanted[column], minimumChars_.value(column, 4) * charWidth + kCellPaddingPx);
    }
    const int available = view_->viewport()->width();
    if (std::accumulate(minimum.begin(), minimum.end(), 0) > available) {
        // Not even the minimums fit (a narrow column, a larger font): they
        // give way too, the largest first, down to four characters each.
        QVector<int> floor(columns);
        for (int column = 0; column < columns; ++column) {
            floor[column] = std::min(minimum[column], 4 * charWidth + kCellPaddingPx / 2);
        }
        minimum = fittedWidths(minimum, floor, available, -1);
    }
    const QVector<int> widths = fittedWidths(wanted, minimum, available, stretch_);
    for (int column = 0; column < columns; ++column) {
        view_->horizontalHeader()->resizeSection(column, widths[column]);
    }
}

} // namespace ronny::widgets
