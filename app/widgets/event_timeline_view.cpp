#include "widgets/event_timeline_view.hpp"

#include <QHeaderView>
#include <QPainter>
#include <QPixmap>
#include <QScrollBar>
#include <algorithm>

#include "report_page/mission_colours.hpp"
#include "widgets/mission_texts.hpp"
#include "widgets/paint_throttle.hpp"

namespace ronny::widgets {

namespace {
constexpr int kTimeRole = Qt::UserRole;       // quint64 session time
constexpr int kSerialRole = Qt::UserRole + 1; // the event's place in all events added
constexpr int kStartRole = Qt::UserRole + 2;  // a mission start
constexpr int kMissionStartRole = Qt::UserRole + 3; // the start its mission time counts from
// Merged bursts grow the most recent events: these are looked at again.
constexpr int kRecentToRefresh = 16;

QIcon kindIcon(mission::EventKind kind)
{
    QPixmap swatch(10, 10);
    swatch.fill(report_page::eventColour(kind));
    return QIcon(swatch);
}
} // namespace

EventTimelineView::EventTimelineView(QWidget *parent) : QTreeWidget(parent)
{
    setColumnCount(3);
    setHeaderLabels({tr("Time"), tr("Mission"), tr("Event")});
    headerItem()->setToolTip(TimeColumn, tr("Session time: as the replay's clock counts"));
    headerItem()->setToolTip(MissionTimeColumn, tr("Time since the mission's start"));
    setRootIsDecorated(false);
    setUniformRowHeights(true);
    setSelectionMode(QAbstractItemView::SingleSelection);
    setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
    setTextElideMode(Qt::ElideRight);
    header()->setStretchLastSection(true);
    header()->setSectionResizeMode(TimeColumn, QHeaderView::ResizeToContents);
    header()->setSectionResizeMode(MissionTimeColumn, QHeaderView::ResizeToContents);
    // The time columns fit the rows on screen: measuring every row's text
    // (up to Timeline::kMaxEvents of them) after each new event cost more
    // than all the rest under a flood of missions.
    header()->setResizeContentsPrecision(0);
    // However often events come, the view scrolls to the newest at most
    // once a paint frame (scrolling lays out every row first).
    scrollTimer_.setSingleShot(true);
    scrollTimer_.setInterval(PaintThrottle::kIntervalMs);
    connect(&scrollTimer_, &QTimer::timeout, this, [this] {
        if (following_) {
            scrollToBottom();
        }
    });
    connect(this, &QTreeWidget::itemClicked, this, [this](QTreeWidgetItem *item) {
        if (seekable_) {
            emit seekRequested(item->data(TimeColumn, kTimeRole).toULongLong());
        }
    });
    connect(this, &QTreeWidget::itemActivated, this, [this](QTreeWidgetItem *item) {
        if (seekable_) {
            emit seekRequested(item->data(TimeColumn, kTimeRole).toULongLong());
        }
    });
    // Follows the newest event unless the user scrolled back to read.
    connect(verticalScrollBar(), &QScrollBar::valueChanged, this,
            [this](int value) { following_ = value == verticalScrollBar()->maximum(); });
}

QString EventTimelineView::textOf(const mission::TimelineEvent &event)
{
    const QString text = QString::fromStdString(event.text);
    return event.count > 1 ? tr("%1 (%2 times)").arg(text).arg(event.count) : text;
}

void EventTimelineView::clearEvents()
{
    clear();
    scrollTimer_.stop();
    shown_ = nullptr;
    shownAdded_ = 0;
    shownDropped_ = 0;
    following_ = true;
}

void EventTimelineView::showTimeline(const mission::Timeline &timeline)
{
    if (&timeline != shown_ || timeline.added() < shownAdded_ || timeline.dropped() < shownDropped_) {
        clearEvents();
        shown_ = &timeline;
    }
    forgetDropped(timeline.dropped());
    const std::deque<mission::TimelineEvent> &events = timeline.events();
    const std::size_t fresh = timeline.added() - shownAdded_;
    const std::size_t first = events.size() - std::min(fresh, events.size());
    // Only the rows from the first one inserted (or the latest one passed,
    // which a new event may follow) change their shade.
    int firstChanged = nowUs_ ? currentRow() : topLevelItemCount();
    for (std::size_t i = first; i < events.size(); ++i) {
        firstChanged = std::min(firstChanged, append(events[i], timeline.dropped() + i));
    }
    shownAdded_ = timeline.added();
    refreshTexts(timeline);
    if (fresh > 0) {
        shade(firstChanged, topLevelItemCount());
        if (following_ && !scrollTimer_.isActive()) {
            scrollTimer_.start();
        }
    }
}

// The timeline dropped its oldest events for its bound: their rows go, the
// others stay as they are. The rows are in time order and the drops in the
// order the events were added, so the dropped rows are at the top, give or
// take an inferred phase listed before an event added earlier.
void EventTimelineView::forgetDropped(std::size_t dropped)
{
    const std::size_t shownUpTo = std::min(dropped, shownAdded_);
    std::size_t toRemove = shownUpTo > shownDropped_ ? shownUpTo - shownDropped_ : 0;
    shownDropped_ = dropped;
    int row = 0;
    while (toRemove > 0 && row < topLevelItemCount()) {
        int run = 0;
        while (row + run < topLevelItemCount() && static_cast<std::size_t>(run) < toRemove &&
               serialOf(row + run) < dropped) {
            ++run;
        }
        if (run == 0) {
            ++row;
            continue;
        }
        model()->removeRows(row, run);
        toRemove -= static_cast<std::size_t>(run);
    }
}

std::size_t EventTimelineView::serialOf(int row) const
{
    return static_cast<std::size_t>(topLevelItem(row)->data(EventColumn, kSerialRole).toULongLong());
}

// The row the event went to.
int EventTimelineView::append(const mission::TimelineEvent &event, std::size_t serial)
{
    auto *item = new QTreeWidgetItem;
    item->setData(TimeColumn, kTimeRole, QVariant::fromValue<quint64>(event.timeUs));
    item->setData(EventColumn, kSerialRole, QVariant::fromValue<quint64>(serial));
    item->setData(EventColumn, kStartRole, event.kind == mission::EventKind::MissionStart);
    item->setText(TimeColumn, clockText(event.timeUs));
    item->setText(EventColumn, textOf(event));
    item->setToolTip(EventColumn, textOf(event));
    item->setIcon(EventColumn, kindIcon(event.kind));
    // In time order: an inferred phase may begin before events already
    // listed (its start is known only afterwards).
    int row = topLevelItemCount();
    while (row > 0 && eventTimeUs(row - 1) > event.timeUs) {
        --row;
    }
    insertTopLevelItem(row, item);
    updateMissionTimes(row);
    return row;
}

// The mission column counts from the latest mission start at or before each
// event (each row keeps the start it counts from): an insertion changes its
// own row and the rows after it up to the next start.
void EventTimelineView::updateMissionTimes(int row)
{
    for (int i = row; i < topLevelItemCount(); ++i) {
        QTreeWidgetItem *item = topLevelItem(i);
        const bool isStart = item->data(EventColumn, kStartRole).toBool();
        const QVariant before = i > 0 ? topLevelItem(i - 1)->data(MissionTimeColumn, kMissionStartRole) : QVariant();
        const QVariant start = isStart ? QVariant::fromValue<quint64>(eventTimeUs(i)) : before;
        if (i > row && item->data(MissionTimeColumn, kMissionStartRole) == start) {
            break; // counted from the same start as before: so are the rest
        }
        item->setData(MissionTimeColumn, kMissionStartRole, start);
        item->setText(MissionTimeColumn,
                      start.isValid() ? clockText(eventTimeUs(i) - start.toULongLong()) : QString());
    }
}

// A burst merged into an event already shown changes its count.
void EventTimelineView::refreshTexts(const mission::Timeline &timeline)
{
    const std::deque<mission::TimelineEvent> &events = timeline.events();
    const int rows = topLevelItemCount();
    for (int row = std::max(0, rows - kRecentToRefresh); row < rows; ++row) {
        QTreeWidgetItem *item = topLevelItem(row);
        const auto serial = item->data(EventColumn, kSerialRole).toULongLong();
        if (serial < timeline.dropped()) {
            continue;
        }
        const auto index = static_cast<std::size_t>(serial - timeline.dropped());
        if (index < events.size()) {
            const QString text = textOf(events[index]);
            if (item->text(EventColumn) != text) {
                item->setText(EventColumn, text);
                item->setToolTip(EventColumn, text);
            }
        }
    }
}

void EventTimelineView::setNow(std::optional<uint64_t> nowUs)
{
    if (nowUs == nowUs_) {
        return;
    }
    const int before = currentRow();
    const bool hadNow = nowUs_.has_value();
    nowUs_ = nowUs;
    const int after = currentRow();
    if (hadNow != nowUs_.has_value()) {
        shade(0, topLevelItemCount());
        return;
    }
    // Only the rows between the old and the new time change.
    shade(std::min(before, after), std::max(before, after) + 1);
}

void EventTimelineView::setSeekable(bool seekable)
{
    seekable_ = seekable;
    setToolTip(seekable ? tr("Click an event to go there in the replay") : QString());
}

int EventTimelineView::currentRow() const
{
    if (!nowUs_) {
        return topLevelItemCount() - 1;
    }
    // The rows are in time order: the first one after now, less one.
    int low = 0;
    int high = topLevelItemCount();
    while (low < high) {
        const int middle = (low + high) / 2;
        if (eventTimeUs(middle) <= *nowUs_) {
            low = middle + 1;
        } else {
            high = middle;
        }
    }
    return low - 1;
}

// Events still to come are faint; the latest one passed is bold (rows
// [from, to) are looked at).
void EventTimelineView::shade(int from, int to)
{
    const int current = nowUs_ ? currentRow() : -1;
    const QBrush faint = palette().brush(QPalette::Disabled, QPalette::Text);
    const QBrush normal = palette().brush(QPalette::Active, QPalette::Text);
    for (int i = std::max(0, from); i < std::min(to, topLevelItemCount()); ++i) {
        QTreeWidgetItem *item = topLevelItem(i);
        const bool toCome = i > current && nowUs_.has_value();
        QFont font = item->font(EventColumn);
        const QBrush &brush = toCome ? faint : normal;
        if (font.bold() == (i == current) && item->foreground(EventColumn) == brush) {
            continue;
        }
        font.setBold(i == current);
        for (int column = 0; column < columnCount(); ++column) {
            item->setFont(column, font);
            item->setForeground(column, brush);
        }
    }
}

uint64_t EventTimelineView::eventTimeUs(int row) const
{
    const QTreeWidgetItem *item = topLevelItem(row);
    return item ? item->data(TimeColumn, kTimeRole).toULongLong() : 0;
}

QString EventTimelineView::eventText(int row) const
{
    const QTreeWidgetItem *item = topLevelItem(row);
    return item ? item->text(EventColumn) : QString();
}

} // namespace ronny::widgets
