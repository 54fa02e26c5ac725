#include "runscore/run_trace.hpp"

#include "recording/event_file.hpp"

namespace ronny::runscore {

uint64_t RunTrace::alignUs() const
{
    if (startUs) {
        return *startUs;
    }
    return points.empty() ? 0 : points.front().timeUs;
}

namespace {
// The five distances of a reading the robot sent, or nothing.
const std::array<uint16_t, RONNY_IR_COUNT> *readingOf(const recording::TimedEvent &timed)
{
    if (timed.event.isError || timed.direction != recording::Direction::Received) {
        return nullptr;
    }
    if (const auto *relay = std::get_if<Msg<RONNY_MSG_SENSOR_RELAY>>(&timed.event.message)) {
        return &relay->mm;
    }
    if (const auto *readings = std::get_if<Msg<RONNY_MSG_SENSOR_READINGS>>(&timed.event.message)) {
        return &readings->mm;
    }
    return nullptr;
}
} // namespace

void TraceBuilder::apply(const recording::TimedEvent &event)
{
    scorer_.apply(event);
    const bool hadStart = start_.startUs().has_value();
    start_.apply(event);
    if (!hadStart && start_.startUs()) {
        trace_.startUs = start_.startUs();
        trace_.gains = scorer_.gains(); // the start reports them just before it drives off
    }
    if (trace_.startUs && scorer_.gains() && trace_.gains && *scorer_.gains() != *trace_.gains) {
        trace_.gainsChanged = true;
    }
    if (const auto *mm = readingOf(event)) {
        if (trace_.points.size() >= kMaxPoints) {
            trace_.cut = true;
        } else {
            TracePoint point;
            point.timeUs = event.timeUs;
            point.mm = *mm;
            point.error = *scorer_.latest(); // this reading's, as the scorer just took it
            trace_.points.push_back(point);
        }
    }
    markStraights();
}

// Straights are known once they end: their readings are marked then.
void TraceBuilder::markStraights()
{
    if (scorer_.straightCount() == straightsMarked_) {
        return;
    }
    const StraightScore &straight = scorer_.straights().back();
    straightsMarked_ = scorer_.straightCount();
    std::size_t i = firstUnmarked_;
    while (i < trace_.points.size() && trace_.points[i].timeUs <= straight.stretch.endUs) {
        TracePoint &point = trace_.points[i];
        point.onStraight = point.timeUs >= straight.stretch.beginUs && point.error.regulated();
        ++i;
    }
    firstUnmarked_ = i;
}

RunTrace TraceBuilder::finish()
{
    scorer_.finish();
    markStraights();
    if (!trace_.gains) {
        trace_.gains = scorer_.gains();
    }
    trace_.score = scorer_.total();
    return trace_;
}

RunTrace traceOfRecording(const std::string &path, std::string *problem)
{
    TraceBuilder builder;
    const recording::EventFileResult read = recording::readEventFile(path, [&builder](const recording::TimedEvent &event) {
        builder.apply(event);
        return true;
    });
    if (problem) {
        *problem = read.problem;
    }
    return builder.finish();
}

} // namespace ronny::runscore
