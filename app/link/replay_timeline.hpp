// A recording made ready for replay: read from its file once, every record
// decoded once (received and sent streams apart, as docs/recording-format.md
// says), and kept in memory with its session time. Seeking is then a binary
// search plus re-applying the decoded messages up to that point, which takes
// milliseconds even for a 30-minute session.
#ifndef RONNY_LINK_REPLAY_TIMELINE_HPP
#define RONNY_LINK_REPLAY_TIMELINE_HPP

#include <QString>
#include <cstdint>
#include <optional>
#include <vector>

#include "protocol/ronny_message.hpp"
#include "recording/reader.hpp"
#include "recording/timed_event.hpp"

namespace ronny::link {

class ReplayTimeline {
public:
    // Reads and decodes a file. Nothing (and the reason in `error`) when it
    // cannot be opened or is not a readable recording; a damaged file loads
    // up to and around its damage, which damage() reports.
    static std::optional<ReplayTimeline> load(const QString &path, QString *error);
    static ReplayTimeline fromRecording(recording::Recording recording, ronny_dialect dialect);

    const recording::SessionHeader &header() const { return *recording_.header; }
    const std::vector<recording::Damage> &damage() const { return recording_.damage; }
    // Every decoded message and error of both directions, in record order,
    // with the session time of the record that held its header byte.
    const std::vector<recording::TimedEvent> &events() const { return events_; }
    // Received bytes per event index range, for the link statistics.
    int64_t receivedBytesBefore(std::size_t eventIndex) const;
    uint64_t durationUs() const;

    // The number of events whose time is at or before timeUs.
    std::size_t eventsUpTo(uint64_t timeUs) const;

private:
    recording::Recording recording_;
    std::vector<recording::TimedEvent> events_;
    // Received bytes of the records fed before each event completed.
    std::vector<int64_t> receivedBytes_;
};

} // namespace ronny::link

#endif
