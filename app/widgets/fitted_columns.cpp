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

QVector<int> fittedWidths(const QVector<int> &wanted, const QVector<int> &minimum, int available)
{
    QVector<int> widths = wanted;
    const int total = std::accumulate(wanted.begin(), wanted.end(), 0);
    if (widths.isEmpty()) {
        return widths;
    }
    if (total <= available) {
        widths.back() += available - total;
        return widths;
    }
    int slack = 0; // how much all columns together may give
    for (int i = 0; i < widths.size(); ++i) {
        slack += std::max(0, wanted[i] - minimum[i]);
    }
    const int excess = total - available;
    for (int i = 0; i < widths.size(); ++i) {
        const int give = std::max(0, wanted[i] - minimum[i]);
        const int taken = slack > 0 ? static_cast<int>((static_cast<qint64>(give) * std::min(excess, slack) + slack - 1) / slack) : 0;
        widths[i] = std::max(minimum[i], wanted[i] - taken);
    }
    return widths;
}

FittedColumns::FittedColumns(QTableView *view, QVector<int> minimumChars)
    : QObject(view), view_(view), viewport_(view->viewport()), minimumChars_(std::move(minimumChars))
{
    view_->horizontalHeader()->setStretchLastSection(false);
    view_->horizontalHeader()->setSectionResizeMode(QHeaderView::Interactive);
    view_->setTextElideMode(Qt::ElideRight);
    view_->setWordWrap(false);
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
        widest = std::max(widest, metrics.horizontalAdvance(text) + kCellPaddingPx);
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
    const QVector<int> widths = fittedWidths(wanted, minimum, view_->viewport()->width());
    for (int column = 0; column < columns; ++column) {
        view_->horizontalHeader()->resizeSection(column, widths[column]);
    }
}

} // namespace ronny::widgets
