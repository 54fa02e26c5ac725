#include "widgets/protocol_inspector.hpp"

#include <QHeaderView>
#include <QScrollBar>
#include <QVBoxLayout>

namespace ronny::widgets {

ProtocolInspector::ProtocolInspector(model::ProtocolLog &log, QWidget *parent)
    : QWidget(parent), log_(log), types_(new QComboBox(this)), table_(new QTableView(this)), hex_(new QLabel(this))
{
    colours_.setSourceModel(&log_);
    filter_.setSourceModel(&colours_);
    filter_.setFilterKeyColumn(model::ProtocolLog::TypeColumn);
    types_->addItem(tr("all messages"), QString());
    table_->setModel(&filter_);
    table_->setTabKeyNavigation(false); // Tab leaves the table; arrows move in it
    table_->setSelectionBehavior(QAbstractItemView::SelectRows);
    table_->setSelectionMode(QAbstractItemView::SingleSelection);
    table_->verticalHeader()->hide();
    table_->horizontalHeader()->setStretchLastSection(true);
    hex_->setTextInteractionFlags(Qt::TextSelectableByMouse);
    hex_->setFont(QFont(QStringLiteral("monospace")));

    auto *layout = new QVBoxLayout(this);
    layout->addWidget(types_);
    layout->addWidget(table_, 1);
    layout->addWidget(hex_);

    connect(types_, &QComboBox::currentIndexChanged, this,
            [this] { setTypeFilter(types_->currentData().toString()); });
    connect(&log_, &QAbstractItemModel::rowsInserted, this, &ProtocolInspector::noteTypes);
    // Following is the user's choice, read from the scroll bar: at the
    // bottom means follow.
    QScrollBar *bar = table_->verticalScrollBar();
    connect(bar, &QScrollBar::valueChanged, this, [this, bar](int value) { following_ = value >= bar->maximum(); });
    connect(bar, &QScrollBar::rangeChanged, this, [this, bar] {
        if (following_) {
            bar->setValue(bar->maximum());
        }
    });
    connect(table_->selectionModel(), &QItemSelectionModel::currentRowChanged, this, &ProtocolInspector::showSelected);
}

void ProtocolInspector::setTypeFilter(const QString &type)
{
    if (type.isEmpty()) {
        filter_.setFilterRegularExpression(QRegularExpression());
    } else {
        filter_.setFilterRegularExpression(
            QRegularExpression(QStringLiteral("^%1$").arg(QRegularExpression::escape(type))));
    }
    const int index = types_->findData(type);
    if (index >= 0 && index != types_->currentIndex()) {
        types_->setCurrentIndex(index);
    }
}

void ProtocolInspector::noteTypes(const QModelIndex &, int first, int last)
{
    for (int row = first; row <= last; ++row) {
        const QString type = model::ProtocolLog::typeOf(log_.entry(row).event);
        if (types_->findData(type) < 0) {
            types_->addItem(type, type);
        }
    }
}

void ProtocolInspector::showSelected()
{
    const QModelIndex current = filter_.mapToSource(table_->currentIndex());
    hex_->setText(current.isValid() ? log_.hexOf(current.row()) : QString());
}

} // namespace ronny::widgets
