// The event list under a flood of missions: events that arrive many at a
// time, and more of them than the timeline keeps, end in the list exactly
// once each, in time order, with the view scrolled to the newest; the rows
// of the events the timeline dropped go, the others stay.
#include <QScrollBar>
#include <algorithm>
#include <gtest/gtest.h>
#include <vector>

#include "mission/timeline.hpp"
#include "tests/support/event_loop.hpp"
#include "widgets/event_timeline_view.hpp"

using namespace ronny;
using ronny::widgets::EventTimelineView;
using ronny::test::spin;
using ronny::test::waitUntil;

namespace {
// Event `n` of the flood, 10 ms apart; every 50th is an inferred phase whose
// start, 25 ms before its own place, comes before the two events added just
// before it (it is listed above them).
mission::TimelineEvent floodEvent(std::size_t n)
{
    mission::TimelineEvent event;
    event.timeUs = 1'000'000 + 10'000 * static_cast<uint64_t>(n);
    if (n % 50 == 49) {
        event.timeUs -= 25'000;
    }
    event.text = "event " + std::to_string(n);
    return event;
}

// The timeline's events as a person reads them: by time, those of one
// instant in the order they came.
std::vector<mission::TimelineEvent> inTimeOrder(const mission::Timeline &timeline)
{
    std::vector<mission::TimelineEvent> events(timeline.events().begin(), timeline.events().end());
    std::stable_sort(events.begin(), events.end(),
                     [](const auto &a, const auto &b) { return a.timeUs < b.timeUs; });
    return events;
}

void expectListedOnceEachInOrder(const EventTimelineView &view, const mission::Timeline &timeline)
{
    const std::vector<mission::TimelineEvent> expected = inTimeOrder(timeline);
    ASSERT_EQ(static_cast<std::size_t>(view.eventCount()), expected.size());
    for (std::size_t row = 0; row < expected.size(); ++row) {
        const int at = static_cast<int>(row);
        ASSERT_EQ(view.eventText(at).toStdString(), expected[row].text) << "row " << row;
        ASSERT_EQ(view.eventTimeUs(at), expected[row].timeUs) << "row " << row;
    }
}

// More rows than fit, and the view at the end of them.
bool scrolledToTheNewest(const EventTimelineView &view)
{
    const QScrollBar *bar = view.verticalScrollBar();
    return bar->maximum() > 0 && bar->value() == bar->maximum();
}

void addFlood(mission::Timeline &timeline, std::size_t count)
{
    for (std::size_t i = 0; i < count; ++i) {
        timeline.add(floodEvent(timeline.added()));
    }
}
} // namespace

TEST(EventTimeline, BurstsEndInTheListOnceEachInOrderAtTheBottom)
{
    EventTimelineView view;
    view.resize(420, 300);
    view.show();
    mission::Timeline timeline;
    // Bursts of 997 events, one call each (the window calls once per batch
    // of messages), until the timeline has dropped more than it keeps.
    while (timeline.added() < 2 * mission::Timeline::kMaxEvents + 500) {
        addFlood(timeline, 997);
        view.showTimeline(timeline);
    }
    ASSERT_GT(timeline.dropped(), mission::Timeline::kMaxEvents);
    expectListedOnceEachInOrder(view, timeline);

    // Within a few paint frames the newest event is on screen.
    ASSERT_TRUE(waitUntil([&] { return scrolledToTheNewest(view); }, 1000)) << view.verticalScrollBar()->value();
    const QRect newest = view.visualItemRect(view.topLevelItem(view.eventCount() - 1));
    EXPECT_TRUE(view.viewport()->rect().contains(newest)) << newest.y() << " of " << view.viewport()->height();

    // One event at a time, past the bound: still each once, in order.
    for (int i = 0; i < 120; ++i) {
        addFlood(timeline, 1);
        view.showTimeline(timeline);
    }
    expectListedOnceEachInOrder(view, timeline);
}

TEST(EventTimeline, ReadingBackIsNotScrolledAwayByNewEvents)
{
    EventTimelineView view;
    view.resize(420, 300);
    view.show();
    mission::Timeline timeline;
    addFlood(timeline, 400);
    view.showTimeline(timeline);
    ASSERT_TRUE(waitUntil([&] { return scrolledToTheNewest(view); }, 1000)) << view.verticalScrollBar()->value();
    view.verticalScrollBar()->setValue(0); // the person scrolls back to read the first events
    addFlood(timeline, 400);
    view.showTimeline(timeline);
    spin(200);
    EXPECT_EQ(view.verticalScrollBar()->value(), 0);
    expectListedOnceEachInOrder(view, timeline);
}
