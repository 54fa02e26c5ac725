// What a replay's seek bar marks: the moments worth jumping to, found while
// the recording is read once when it opens. Mode changes and the goal come
// from the robot's messages; link loss from silences in what the robot sent
// (it sends sensor data at 5 Hz, so a second without a byte means the link
// was gone); decoder errors and damage from the reading itself. Marks of the
// same kind close together are one mark (with a count), and there are at
// most kMaxMarks of them, so a file full of errors cannot flood the bar.
#ifndef RONNY_LINK_REPLAY_MARKS_HPP
#define RONNY_LINK_REPLAY_MARKS_HPP

#include <QString>
#include <cstdint>
#include <optional>
#include <vector>

#include "recording/record.hpp"
#include "recording/timed_event.hpp"

namespace ronny::link {

struct ReplayMark {
    enum class Kind { ModeChange, GoalFound, LinkLoss, DecoderError, Damage };
    Kind kind = Kind::ModeChange;
    uint64_t timeUs = 0; // session time, as the replay plays it
    QString text;        // for people: "autonomous mode", "no bytes for 3.2 s", ...
    uint64_t count = 1;  // how many such moments this mark stands for
};

class ReplayMarks {
public:
    static constexpr std::size_t kMaxMarks = 500;
    // A silence of the robot longer than this is a link loss.
    static constexpr uint64_t kLinkLossUs = 1000000;
    // Marks of one kind closer than this are merged.
    static constexpr uint64_t kMergeUs = 1000000;

    // Every record of the file, in order, with its playing time.
    void addRecord(const recording::Record &record);
    // Every decoded event, in order.
    void addEvent(const recording::TimedEvent &event);
    // Damage at the end of the file (no record follows it).
    void addDamageAtEnd(uint64_t timeUs);

    const std::vector<ReplayMark> &marks() const { return marks_; }
    // Moments that found no room (beyond kMaxMarks).
    uint64_t dropped() const { return dropped_; }

private:
    void add(ReplayMark::Kind kind, uint64_t timeUs, const QString &text);

    std::vector<ReplayMark> marks_;
    uint64_t dropped_ = 0;
    std::optional<uint64_t> lastReceivedUs_;
    std::optional<uint16_t> mode_; // the message id of the last mode reported
};

// "mode change", "goal found", ...: the kind in words.
QString markKindName(ReplayMark::Kind kind);
// The mark in words, its kind said once: "goal found", "mode change: manual
// mode", "decoder errors (3 times)".
QString describeMark(const ReplayMark &mark);

} // namespace ronny::link

#endif
