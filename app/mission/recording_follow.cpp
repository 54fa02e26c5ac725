#include "mission/recording_follow.hpp"

#include "recording/event_file.hpp"
#include "recording/timed_decoder.hpp"

namespace ronny::mission {

namespace {

// Damage the parser found since `noted`, onto the timeline at timeUs.
void noteNewDamage(const recording::RecordingParser &parser, std::size_t &noted, uint64_t timeUs,
                   MissionTracker &tracker)
{
    for (; noted < parser.damage().size(); ++noted)
        tracker.noteDamage(timeUs, "recording " + recording::describe(parser.damage()[noted]));
}

// The tracker takes the events one by one, so the observer sees each with
// the tracker as it stands after it.
void applyEach(const std::vector<recording::TimedEvent> &events, MissionTracker &tracker,
               const EventObserver &alsoEach)
{
    for (const recording::TimedEvent &event : events) {
        tracker.apply(event);
        if (alsoEach)
            alsoEach(event);
    }
}

} // namespace

FollowedRecording followRecording(recording::RecordStream &stream, MissionTracker &tracker,
                                  std::optional<ronny_dialect> dialect, const EventObserver &alsoEach)
{
    FollowedRecording followed;
    if (!stream.readHeader()) {
        followed.damage = stream.parser().damage();
        followed.damageCount = stream.parser().damageCount();
        followed.readFailed = stream.readFailed();
        return followed;
    }
    followed.header = stream.parser().header();
    followed.dialect = dialect.value_or(recording::dialectOf(*followed.header));
    recording::TimedDecoder decoder(followed.dialect);
    std::vector<recording::TimedEvent> events;
    std::size_t noted = 0;
    recording::Record record;
    while (stream.next(record)) {
        noteNewDamage(stream.parser(), noted, record.timeUs, tracker);
        events.clear();
        decoder.feed(record, events);
        applyEach(events, tracker, alsoEach);
        followed.lengthUs = record.timeUs;
    }
    events.clear();
    decoder.finish(events);
    applyEach(events, tracker, alsoEach);
    noteNewDamage(stream.parser(), noted, followed.lengthUs.value_or(0), tracker);
    tracker.finish();
    followed.damage = stream.parser().damage();
    followed.damageCount = stream.parser().damageCount();
    followed.records = stream.recordsRead();
    followed.readFailed = stream.readFailed();
    return followed;
}

} // namespace ronny::mission
