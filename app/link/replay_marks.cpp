#include "link/replay_marks.hpp"

#include <QObject>

#include "protocol/ronny_message.hpp"

namespace ronny::link {

QString markKindName(ReplayMark::Kind kind)
{
    switch (kind) {
    case ReplayMark::Kind::ModeChange: return QObject::tr("mode change");
    case ReplayMark::Kind::GoalFound: return QObject::tr("goal found");
    case ReplayMark::Kind::LinkLoss: return QObject::tr("link loss");
    case ReplayMark::Kind::DecoderError: return QObject::tr("decoder errors");
    case ReplayMark::Kind::Damage: return QObject::tr("file damage");
    }
    return {};
}

QString describeMark(const ReplayMark &mark)
{
    const QString kind = markKindName(mark.kind);
    // A text that names its kind already ("goal found", "decoder error")
    // is said alone.
    const bool namesItsKind = mark.text.startsWith(kind, Qt::CaseInsensitive) ||
                              kind.startsWith(mark.text, Qt::CaseInsensitive);
    const QString what = namesItsKind ? mark.text : QObject::tr("%1: %2").arg(kind, mark.text);
    return mark.count > 1 ? QObject::tr("%1 (%2 times)").arg(what).arg(mark.count) : what;
}

void ReplayMarks::addRecord(const recording::Record &record)
{
    if (record.followsDamage) {
        add(ReplayMark::Kind::Damage, record.timeUs, QObject::tr("damaged bytes skipped before byte %1").arg(record.fileOffset));
    }
    if (record.direction != recording::Direction::Received) {
        return;
    }
    if (lastReceivedUs_ && record.timeUs - *lastReceivedUs_ > kLinkLossUs) {
        const double seconds = static_cast<double>(record.timeUs - *lastReceivedUs_) / 1e6;
        add(ReplayMark::Kind::LinkLoss, *lastReceivedUs_, QObject::tr("no bytes from the robot for %1 s").arg(seconds, 0, 'f', 1));
    }
    lastReceivedUs_ = record.timeUs;
}

void ReplayMarks::addEvent(const recording::TimedEvent &timed)
{
    if (timed.direction != recording::Direction::Received) {
        return;
    }
    const ronny::Event &event = timed.event;
    if (event.isError) {
        add(ReplayMark::Kind::DecoderError, timed.timeUs, QObject::tr("decoder error"));
        return;
    }
    const ronny_msg_id id = ronny::idOf(event.message);
    if (id == RONNY_MSG_AUTONOMOUS_MODE || id == RONNY_MSG_MANUAL_MODE) {
        if (!mode_ || *mode_ != id) {
            add(ReplayMark::Kind::ModeChange, timed.timeUs,
                id == RONNY_MSG_AUTONOMOUS_MODE ? QObject::tr("autonomous mode") : QObject::tr("manual mode"));
        }
        mode_ = static_cast<uint16_t>(id);
    } else if (id == RONNY_MSG_MAPPED_GOAL) {
        add(ReplayMark::Kind::GoalFound, timed.timeUs, QObject::tr("goal found"));
    }
}

void ReplayMarks::addDamageAtEnd(uint64_t timeUs)
{
    add(ReplayMark::Kind::Damage, timeUs, QObject::tr("the file ends in damaged bytes"));
}

void ReplayMarks::add(ReplayMark::Kind kind, uint64_t timeUs, const QString &text)
{
    // Mode changes are each worth a mark; a burst of anything else is one.
    if (kind != ReplayMark::Kind::ModeChange) {
        const auto apart = [timeUs](const ReplayMark &mark) {
            return timeUs > mark.timeUs ? timeUs - mark.timeUs : mark.timeUs - timeUs;
        };
        for (auto mark = marks_.rbegin(); mark != marks_.rend() && apart(*mark) <= kMergeUs; ++mark) {
            if (mark->kind == kind) {
                ++mark->count;
                return;
            }
        }
    }
    if (marks_.size() >= kMaxMarks) {
        ++dropped_;
        return;
    }
    marks_.push_back({kind, timeUs, text, 1});
}

} // namespace ronny::link
