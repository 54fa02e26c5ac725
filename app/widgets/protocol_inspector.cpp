#include "widgets/protocol_inspector.hpp"

#include <QEvent>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QMenu>
#include <QScrollBar>
#include <QStyle>
#include <QVBoxLayout>
#include <QWidgetAction>
#include <algorithm>

namespace ronny::widgets {

ProtocolInspector::ProtocolInspector(model::ProtocolLog &log, QWidget *parent)
    : QWidget(parent), log_(log), filter_(log), direction_(new QComboBox(this)), typeButton_(new QToolButton(this)),
      types_(new QListWidget), text_(new QLineEdit(this)), table_(new QTableView(this)), hex_(new QLabel(this))
{
    colours_.setSourceModel(&log_);
    filter_.setSourceModel(&colours_);
    direction_->addItem(tr("both directions"), QVariant::fromValue(static_cast<int>(DirectionFilter::Both)));
    direction_->addItem(tr("PC → robot"), QVariant::fromValue(static_cast<int>(DirectionFilter::ToRobot)));
    direction_->addItem(tr("robot → PC"), QVariant::fromValue(static_cast<int>(DirectionFilter::FromRobot)));
    direction_->setToolTip(tr("Show the messages of one direction only"));

    // The type list opens from a button; it stays open while types are
    // checked, so several are picked in one go.
    auto *menu = new QMenu(typeButton_);
    auto *listAction = new QWidgetAction(menu);
    listAction->setDefaultWidget(types_);
    menu->addAction(listAction);
    typeButton_->setMenu(menu);
    typeButton_->setPopupMode(QToolButton::InstantPopup);
    typeButton_->setToolTip(tr("Show the checked message types only (none checked: all)"));
    typeButton_->setText(tr("all types"));

    text_->setPlaceholderText(tr("text in header, type or fields"));
    text_->setClearButtonEnabled(true);

    table_->setModel(&filter_);
    table_->setTabKeyNavigation(false); // Tab leaves the table; arrows move in it
    table_->setSelectionBehavior(QAbstractItemView::SelectRows);
    table_->setSelectionMode(QAbstractItemView::SingleSelection);
    table_->verticalHeader()->hide();
    table_->horizontalHeader()->setStretchLastSection(true);
    // The fields column takes what is left (its text elided; the hex view
    // under the table has the whole frame): the table never scrolls
    // sideways, also in the 436 px of a 1024 x 600 window's dock.
    table_->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
    table_->horizontalHeader()->setSectionResizeMode(model::ProtocolLog::TypeColumn, QHeaderView::Fixed);
    hex_->setTextInteractionFlags(Qt::TextSelectableByMouse);
    hex_->setFont(QFont(QStringLiteral("monospace")));

    auto *filters = new QHBoxLayout;
    filters->addWidget(direction_);
    filters->addWidget(typeButton_);
    filters->addWidget(text_, 1);
    auto *layout = new QVBoxLayout(this);
    layout->addLayout(filters);
    layout->addWidget(table_, 1);
    layout->addWidget(hex_);

    connect(direction_, &QComboBox::currentIndexChanged, this, [this] {
        filter_.setDirection(static_cast<DirectionFilter>(direction_->currentData().toInt()));
    });
    connect(types_, &QListWidget::itemChanged, this, &ProtocolInspector::applyCheckedTypes);
    connect(text_, &QLineEdit::textChanged, &filter_, &InspectorFilter::setText);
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
    fitTypeColumn();
}

void ProtocolInspector::setTypeFilter(const QString &type)
{
    setTypeFilter(type.isEmpty() ? QSet<QString>() : QSet<QString>{type});
}

void ProtocolInspector::setTypeFilter(const QSet<QString> &types)
{
    const QSignalBlocker quiet(types_);
    for (int i = 0; i < types_->count(); ++i) {
        QListWidgetItem *item = types_->item(i);
        item->setCheckState(types.contains(item->text()) ? Qt::Checked : Qt::Unchecked);
    }
    applyCheckedTypes();
}

void ProtocolInspector::setDirectionFilter(DirectionFilter direction)
{
    direction_->setCurrentIndex(direction_->findData(static_cast<int>(direction)));
}

void ProtocolInspector::setTextFilter(const QString &text) { text_->setText(text); }

void ProtocolInspector::applyCheckedTypes()
{
    QSet<QString> checked;
    for (int i = 0; i < types_->count(); ++i) {
        if (types_->item(i)->checkState() == Qt::Checked) {
            checked.insert(types_->item(i)->text());
        }
    }
    filter_.setTypes(checked);
    typeButton_->setText(checked.isEmpty()   ? tr("all types")
                         : checked.size() == 1 ? *checked.begin()
                                               : tr("%1 types").arg(checked.size()));
}

void ProtocolInspector::noteTypes(const QModelIndex &, int first, int last)
{
    // Only a type not seen before costs a name and a search of the list:
    // a flood brings thousands of rows a batch, nearly all of known types.
    bool added = false;
    for (int row = first; row <= last; ++row) {
        const ronny::Event &event = log_.entry(row).event;
        const std::size_t key = event.isError ? kErrorTypeKey : static_cast<std::size_t>(ronny::idOf(event.message));
        if (seenTypes_.test(key)) {
            continue;
        }
        seenTypes_.set(key);
        const QString type = model::ProtocolLog::typeOf(event);
        if (types_->findItems(type, Qt::MatchExactly).isEmpty()) {
            const QSignalBlocker quiet(types_);
            auto *item = new QListWidgetItem(type, types_);
            item->setFlags(Qt::ItemIsEnabled | Qt::ItemIsUserCheckable);
            item->setCheckState(Qt::Unchecked);
            added = true;
        }
    }
    if (added) {
        types_->sortItems();
        fitTypeColumn();
    }
}

void ProtocolInspector::fitTypeColumn()
{
    const QFontMetrics metrics(table_->font());
    int widest = metrics.horizontalAdvance(log_.headerData(model::ProtocolLog::TypeColumn, Qt::Horizontal,
                                                           Qt::DisplayRole).toString());
    for (int i = 0; i < types_->count(); ++i) {
        widest = std::max(widest, metrics.horizontalAdvance(types_->item(i)->text()));
    }
    // The item delegate keeps a focus-frame margin plus one pixel on each
    // side of the text; a few pixels more keep it clear of the grid line.
    const int margin = 2 * (table_->style()->pixelMetric(QStyle::PM_FocusFrameHMargin, nullptr, table_) + 1) + 6;
    table_->horizontalHeader()->resizeSection(model::ProtocolLog::TypeColumn, widest + margin);
}

void ProtocolInspector::changeEvent(QEvent *event)
{
    QWidget::changeEvent(event);
    if (event->type() == QEvent::FontChange || event->type() == QEvent::StyleChange) {
        fitTypeColumn();
    }
}

void ProtocolInspector::showSelected()
{
    const QModelIndex current = filter_.mapToSource(table_->currentIndex());
    hex_->setText(current.isValid() ? log_.hexOf(current.row()) : QString());
}

} // namespace ronny::widgets
