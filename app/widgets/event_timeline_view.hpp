// What happened when: the session's events (mission start, every phase,
// the start line, goal found, supplies picked up and left, mode switches,
// link silent and back, collisions, suspect frames, damage) in time order,
// each with its session time and its time in the mission. A click on an
// event asks to go there (the window seeks a replay to it); in a replay the
// whole recording's events are listed and those still to come are faint.
#ifndef RONNY_WIDGETS_EVENT_TIMELINE_VIEW_HPP
#define RONNY_WIDGETS_EVENT_TIMELINE_VIEW_HPP

#include <QTimer>
#include <QTreeWidget>
#include <cstdint>
#include <optional>

#include "mission/timeline.hpp"

namespace ronny::widgets {

class EventTimelineView : public QTreeWidget {
    Q_OBJECT
public:
    enum Column { TimeColumn, MissionTimeColumn, EventColumn };

    explicit EventTimelineView(QWidget *parent = nullptr);

    // Shows `timeline`: appends what was added since the last call and
    // removes the rows of the events it dropped for its bound (the other
    // rows stay); a timeline that was cleared or is another one is shown
    // afresh. Following the newest event, the view scrolls to it within a
    // paint frame.
    void showTimeline(const mission::Timeline &timeline);
    // The session time shown now (a replay's position): later events are
    // still to come. Empty: every event has happened (a live session).
    void setNow(std::optional<uint64_t> nowUs);
    // Whether a click seeks (a replay is shown).
    void setSeekable(bool seekable);
    void clearEvents();

    int eventCount() const { return topLevelItemCount(); }
    uint64_t eventTimeUs(int row) const;
    QString eventText(int row) const;
    // The row of the latest event at or before the time shown (-1: none).
    int currentRow() const;

signals:
    void seekRequested(quint64 timeUs);

private:
    int append(const mission::TimelineEvent &event, std::size_t serial);
    void forgetDropped(std::size_t dropped);
    std::size_t serialOf(int row) const;
    void updateMissionTimes(int row);
    void refreshTexts(const mission::Timeline &timeline);
    void shade(int from, int to);
    static QString textOf(const mission::TimelineEvent &event);

    const mission::Timeline *shown_ = nullptr;
    std::size_t shownAdded_ = 0;
    std::size_t shownDropped_ = 0;
    std::optional<uint64_t> nowUs_;
    bool seekable_ = false;
    bool following_ = true; // scrolled to the newest event
    QTimer scrollTimer_;    // a scroll to the newest event is due
};

} // namespace ronny::widgets

#endif
