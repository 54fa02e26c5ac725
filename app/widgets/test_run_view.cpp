#include "widgets/test_run_view.hpp"

#include <QHeaderView>
#include <QLocale>
#include <QVBoxLayout>

#include "runscore/score_text.hpp"

namespace ronny::widgets {

TestRunView::TestRunView(const model::TestRunScore &score, QWidget *parent)
    : QWidget(parent), score_(score), table_(new QTableWidget(0, ColumnCount, this)), totals_(new QLabel(this))
{
    table_->setHorizontalHeaderLabels({tr("#"), tr("at"), tr("length"), tr("RMS"), tr("peak"), tr("crossings/m"), tr("settings")});
    table_->horizontalHeaderItem(Crossings)->setToolTip(tr("Zero crossings of the error per metre: how often the robot swung across the line"));
    table_->horizontalHeaderItem(Rms)->setToolTip(tr("Root mean square of the regulator's error e = xv - xh on the straight"));
    table_->verticalHeader()->hide();
    table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
    table_->setSelectionMode(QAbstractItemView::NoSelection);
    table_->setTabKeyNavigation(false);
    table_->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
    // The columns fit the rows on screen: measuring all kMaxRows rows' texts
    // on every new straight cost more than the rest of a flood of missions.
    table_->horizontalHeader()->setResizeContentsPrecision(0);
    table_->horizontalHeader()->setStretchLastSection(true);
    table_->setMinimumHeight(table_->fontMetrics().lineSpacing() * 6);
    totals_->setWordWrap(true);
    totals_->setTextInteractionFlags(Qt::TextSelectableByMouse);
    auto *layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->addWidget(table_, 1);
    layout->addWidget(totals_);
    connect(&score_, &model::TestRunScore::changed, this, &TestRunView::showScore);
    showScore();
}

void TestRunView::showScore()
{
    const runscore::RunScorer &scorer = score_.scorer();
    const auto &straights = scorer.straights();
    const int rows = static_cast<int>(std::min<std::size_t>(straights.size(), kMaxRows));
    // The columns are fitted once, after the refill: fitted to contents, the
    // header measures the rows again after each cell set.
    table_->horizontalHeader()->setSectionResizeMode(QHeaderView::Interactive);
    table_->setRowCount(rows);
    for (int row = 0; row < rows; ++row) {
        const runscore::StraightScore &straight = straights[straights.size() - 1 - static_cast<std::size_t>(row)];
        const QStringList cells = {
            QString::number(straight.number),
            QStringLiteral("%1 s").arg(QLocale().toString(static_cast<double>(straight.stretch.beginUs) / 1e6, 'f', 1)),
            QStringLiteral("%1 m").arg(QLocale().toString(straight.stretch.lengthMm / 1000, 'f', 2)),
            straight.error.samples() ? QStringLiteral("%1 mm").arg(QLocale().toString(straight.error.rmsMm(), 'f', 1)) : tr("-"),
            straight.error.samples() ? QStringLiteral("%1 mm").arg(straight.error.peakMm()) : tr("-"),
            QLocale().toString(straight.error.crossingsPerMetre(), 'f', 2),
            straight.gains ? QString::fromStdString(runscore::describe(*straight.gains)) : tr("not reported")};
        for (int column = 0; column < cells.size(); ++column) {
            auto *item = new QTableWidgetItem(cells[column]);
            item->setToolTip(cells[column]);
            table_->setItem(row, column, item);
        }
    }
    table_->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
    QStringList totals;
    for (const auto &[gains, error] : scorer.byGains()) {
        totals << tr("%1: %2").arg(QString::fromStdString(runscore::describe(gains)),
                                   QString::fromStdString(runscore::describeRun(error)));
    }
    totals_->setText(totals.isEmpty() ? tr("No straight scored yet: the score of each straight shows when the robot "
                                           "leaves it (autonomous mode).")
                                      : totals.join(QLatin1Char('\n')));
}

} // namespace ronny::widgets
