#include "link/replay_marks.hpp"

#include <QCoreApplication>
#include <QObject>
#include <algorithm>

namespace ronny::link {

QString markKindName(ReplayMark::Kind kind)
{
    switch (kind) {
    case ReplayMark::Kind::Mission: return QCoreApplication::translate("ReplayMarks", "mission");
    case ReplayMark::Kind::ModeChange: return QCoreApplication::translate("ReplayMarks", "mode change");
    case ReplayMark::Kind::GoalFound: return QCoreApplication::translate("ReplayMarks", "goal found");
    case ReplayMark::Kind::LinkLoss: return QCoreApplication::translate("ReplayMarks", "link silent or back");
    case ReplayMark::Kind::Collision: return QCoreApplication::translate("ReplayMarks", "collision");
    case ReplayMark::Kind::SuspectFrames: return QCoreApplication::translate("ReplayMarks", "suspect frames");
    case ReplayMark::Kind::DecoderError: return QCoreApplication::translate("ReplayMarks", "decoder errors");
    case ReplayMark::Kind::Damage: return QCoreApplication::translate("ReplayMarks", "file damage");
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
    const QString what = namesItsKind ? mark.text : QCoreApplication::translate("ReplayMarks", "%1: %2").arg(kind, mark.text);
    return mark.count > 1 ? QCoreApplication::translate("ReplayMarks", "%1 (%2 times)").arg(what).arg(mark.count) : what;
}

ReplayMark::Kind markKindOf(mission::EventKind kind)
{
    using mission::EventKind;
    switch (kind) {
    case EventKind::MissionStart:
    case EventKind::PhaseChange:
    case EventKind::StartLine:
    case EventKind::SuppliesPickedUp:
    case EventKind::SuppliesDropped:
    case EventKind::ImplausibleReadings:
    case EventKind::Calibration:
    case EventKind::MissionEnd: return ReplayMark::Kind::Mission;
    case EventKind::GoalFound: return ReplayMark::Kind::GoalFound;
    case EventKind::ModeAutonomous:
    case EventKind::ModeManual: return ReplayMark::Kind::ModeChange;
    case EventKind::LinkSilent:
    case EventKind::LinkBack: return ReplayMark::Kind::LinkLoss;
    case EventKind::Collision: return ReplayMark::Kind::Collision;
    case EventKind::SuspectFrames: return ReplayMark::Kind::SuspectFrames;
    case EventKind::DecoderErrors: return ReplayMark::Kind::DecoderError;
    case EventKind::Damage: return ReplayMark::Kind::Damage;
    }
    return ReplayMark::Kind::Mission;
}

void ReplayMarks::addRecord(const recording::Record &record)
{
    if (record.followsDamage) {
        tracker_.noteDamage(record.timeUs,
                            QCoreApplication::translate("ReplayMarks", "damaged bytes skipped before byte %1").arg(record.fileOffset).toStdString());
    }
}

void ReplayMarks::addEvent(const recording::TimedEvent &event) { tracker_.apply(event); }

void ReplayMarks::addDamageAtEnd(uint64_t timeUs)
{
    tracker_.noteDamage(timeUs, QCoreApplication::translate("ReplayMarks", "the file ends in damaged bytes").toStdString());
}

void ReplayMarks::finish() { tracker_.finish(); }

std::vector<ReplayMark> ReplayMarks::marks() const
{
    std::vector<ReplayMark> marks;
    for (const mission::TimelineEvent &event : tracker_.timeline().events()) {
        if (marks.size() >= kMaxMarks) {
            break;
        }
        marks.push_back({markKindOf(event.kind), event.timeUs, QString::fromStdString(event.text),
                         static_cast<uint64_t>(event.count)});
    }
    std::stable_sort(marks.begin(), marks.end(),
                     [](const ReplayMark &a, const ReplayMark &b) { return a.timeUs < b.timeUs; });
    return marks;
}

} // namespace ronny::link
