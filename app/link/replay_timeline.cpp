#include "link/replay_timeline.hpp"

namespace ronny::link {

ReplayTimeline ReplayTimeline::scan(ReplayCursor &cursor, ScanControl *control)
{
    ReplayTimeline timeline;
    ReplayMarks marks;
    uint64_t lastRecordOffset = 0;
    bool anyRecord = false;
    cursor.setRecordObserver([&](const recording::Record &record) {
        marks.addRecord(record);
        timeline.durationUs_ = record.timeUs;
        lastRecordOffset = record.fileOffset;
        anyRecord = true;
        if (control) {
            control->bytesRead.store(cursor.parser().bytesFed(), std::memory_order_relaxed);
        }
    });
    DecodedBatch scratch;
    const auto goOn = [control] { return !control || !control->cancelled.load(std::memory_order_relaxed); };
    while (goOn()) {
        const recording::TimedEvent *event = cursor.peek();
        if (!event) {
            break;
        }
        marks.addEvent(*event);
        cursor.take(scratch);
        scratch.events.clear();
    }
    cursor.setRecordObserver({});
    const recording::RecordingParser &parser = cursor.parser();
    if (!parser.damage().empty() && (!anyRecord || parser.damage().back().offset > lastRecordOffset)) {
        marks.addDamageAtEnd(timeline.durationUs_);
    }
    marks.finish();
    timeline.header_ = cursor.header();
    timeline.damage_ = parser.damage();
    timeline.damageCount_ = parser.damageCount();
    timeline.eventCount_ = cursor.eventsTaken();
    timeline.fileSize_ = parser.bytesFed();
    timeline.marks_ = marks.marks();
    timeline.events_ = marks.events();
    return timeline;
}

std::optional<ReplayTimeline> ReplayTimeline::load(const QString &path, QString *error)
{
    std::unique_ptr<ReplayCursor> cursor = ReplayCursor::open(path, error);
    if (!cursor) {
        return std::nullopt;
    }
    return scan(*cursor);
}

} // namespace ronny::link
