#include "link/replay_timeline.hpp"

#include <QObject>
#include <algorithm>
#include <system_error>

#include "recording/play_clock.hpp"
#include "recording/timed_decoder.hpp"

namespace ronny::link {

std::optional<ReplayTimeline> ReplayTimeline::load(const QString &path, QString *error)
{
    recording::Recording recording;
    try {
        recording = recording::readRecordingFile(path.toStdString());
    } catch (const std::system_error &failure) {
        if (error) {
            *error = QObject::tr("cannot read %1: %2").arg(path, QString::fromLocal8Bit(failure.what()));
        }
        return std::nullopt;
    }
    if (!recording.readable()) {
        if (error) {
            const QString why = recording.damage.empty()
                                    ? QObject::tr("not a session recording")
                                    : QString::fromStdString(recording::describe(recording.damage.front()));
            *error = QObject::tr("cannot replay %1: %2").arg(path, why);
        }
        return std::nullopt;
    }
    const auto dialectName = recording.header->setting("dialect");
    const ronny_dialect dialect =
        dialectName && *dialectName == "2015" ? RONNY_DIALECT_2015 : RONNY_DIALECT_STANDARD;
    return fromRecording(std::move(recording), dialect);
}

ReplayTimeline ReplayTimeline::fromRecording(recording::Recording recording, ronny_dialect dialect)
{
    ReplayTimeline timeline;
    timeline.recording_ = std::move(recording);
    recording::TimedDecoder decoder(dialect);
    int64_t receivedBytes = 0;
    std::vector<recording::TimedEvent> decoded;
    const auto keep = [&] {
        for (recording::TimedEvent &event : decoded) {
            timeline.events_.push_back(std::move(event));
            timeline.receivedBytes_.push_back(receivedBytes);
        }
        decoded.clear();
    };
    // Times as they play: never backwards, no pause above a minute.
    recording::PlayClock clock;
    for (recording::Record &record : timeline.recording_.records) {
        bool shortened = false;
        record.timeUs = clock.timeOf(record.timeUs, shortened);
        if (record.direction == recording::Direction::Received) {
            receivedBytes += static_cast<int64_t>(record.bytes.size());
        }
        decoder.feed(record, decoded);
        keep();
    }
    decoder.finish(decoded);
    keep();
    return timeline;
}

int64_t ReplayTimeline::receivedBytesBefore(std::size_t eventIndex) const
{
    if (eventIndex == 0 || receivedBytes_.empty()) {
        return 0;
    }
    return receivedBytes_[std::min(eventIndex, receivedBytes_.size()) - 1];
}

uint64_t ReplayTimeline::durationUs() const { return recording_.durationUs(); }

std::size_t ReplayTimeline::eventsUpTo(uint64_t timeUs) const
{
    const auto after = std::upper_bound(events_.begin(), events_.end(), timeUs,
                                        [](uint64_t t, const recording::TimedEvent &event) { return t < event.timeUs; });
    return static_cast<std::size_t>(after - events_.begin());
}

} // namespace ronny::link
