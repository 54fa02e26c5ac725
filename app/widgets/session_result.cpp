#include "widgets/session_result.hpp"

#include <QCoreApplication>
#include <QFileInfo>
#include <QLocale>

#include "recording/event_file.hpp"
#include "runscore/run_scorer.hpp"
#include "runscore/run_start.hpp"
#include "runscore/score_text.hpp"
#include "widgets/off_thread.hpp"

namespace ronny::widgets {

namespace {

// "completed 123.4 s", "over time 900.0 s", "aborted: collision",
// "incomplete": how the mission ended, in the list's few words.
QString missionOutcomeText(const SessionResult &result)
{
    using mission::MissionResult;
    const auto score = [&result] {
        return result.scoreS ? QStringLiteral(" %1 s").arg(QLocale().toString(*result.scoreS, 'f', 1)) : QString();
    };
    switch (*result.mission) {
    case MissionResult::Running:
        return QCoreApplication::translate("SessionResult", "incomplete");
    case MissionResult::Completed:
        return QCoreApplication::translate("SessionResult", "completed") + score();
    case MissionResult::OverTime:
        return QCoreApplication::translate("SessionResult", "over time") + score();
    case MissionResult::Finished:
        return QCoreApplication::translate("SessionResult", "finished without delivery");
    case MissionResult::Aborted:
        // "aborted: collision", the phase the robot stopped in.
        return result.abortedAs ? QCoreApplication::translate("MissionPhase", mission::phaseText(*result.abortedAs)) : QCoreApplication::translate("SessionResult", "aborted");
    }
    return {};
}

QString drivingText(const SessionResult &result)
{
    if (result.driving == SessionResult::Driving::Manual && !result.mission) {
        return QCoreApplication::translate("SessionResult", "manual");
    }
    if (result.mission) {
        return missionOutcomeText(result);
    }
    return result.startS ? QCoreApplication::translate("SessionResult", "autonomous") : QCoreApplication::translate("SessionResult", "not started");
}

} // namespace

QString SessionResult::text() const
{
    if (driving == Driving::None && !gains && !mission) {
        return problem.isEmpty() ? QCoreApplication::translate("SessionResult", "no robot messages") : QString();
    }
    QStringList parts;
    parts << drivingText(*this);
    if (gains) {
        parts << QString::fromStdString(runscore::describe(*gains));
    }
    if (wallError.samples() > 0) {
        parts << QCoreApplication::translate("SessionResult", "RMS %1 mm").arg(QLocale().toString(wallError.rmsMm(), 'f', 1));
    }
    return parts.join(QStringLiteral(", "));
}

QString SessionResult::explanation() const
{
    QStringList lines;
    switch (driving) {
    case Driving::Manual:
        lines << QCoreApplication::translate("SessionResult", "Driven by hand (manual mode).");
        break;
    case Driving::Autonomous:
        lines << (startS ? QCoreApplication::translate("SessionResult", "Autonomous, started %1 s into the session.").arg(QLocale().toString(*startS, 'f', 1))
                         : QCoreApplication::translate("SessionResult", "Autonomous mode, the start button not pressed."));
        break;
    case Driving::None:
        lines << QCoreApplication::translate("SessionResult", "The robot reported no mode.");
        break;
    }
    if (mission) {
        lines << QCoreApplication::translate("SessionResult", "Mission: %1 (%2).")
                     .arg(missionOutcomeText(*this), QString::fromLatin1(mission::resultName(*mission)));
    }
    lines << (gains ? QCoreApplication::translate("SessionResult", "Regulator: %1 (the last reported).").arg(QString::fromStdString(runscore::describe(*gains)))
                    : QCoreApplication::translate("SessionResult", "The regulator settings were not reported."));
    lines << QCoreApplication::translate("SessionResult", "Wall following: %1.").arg(QString::fromStdString(runscore::describeRun(wallError)));
    if (!problem.isEmpty()) {
        lines << problem;
    }
    return lines.join(QLatin1Char('\n'));
}

namespace {

// The last mission of the session, as the report counts it.
void noteMission(const mission::MissionTracker &missions, SessionResult &result)
{
    const mission::Mission *last = missions.currentMission();
    if (!last || !last->startUs) {
        return; // phases without a start button (a station that joined late) make no scored run
    }
    result.mission = missions.resultOf(*last);
    result.abortedAs = last->abortedAs;
    const mission::Score score = missions.scoreOf(*last);
    if (score.completed || score.overTime) {
        result.scoreS = score.totalS;
    }
}

} // namespace

SessionResult readSessionResult(const QString &path)
{
    SessionResult result;
    runscore::RunScorer scorer;
    runscore::RunStart start;
    mission::MissionTracker missions;
    const recording::EventFileResult read =
        recording::readEventFile(path.toStdString(), [&](const recording::TimedEvent &event) {
            missions.apply(event);
            scorer.apply(event);
            start.apply(event);
            if (!event.event.isError && event.direction == recording::Direction::Received) {
                const ronny_msg_id id = ronny::idOf(event.event.message);
                if (id == RONNY_MSG_MANUAL_MODE) {
                    result.driving = SessionResult::Driving::Manual;
                } else if (id == RONNY_MSG_AUTONOMOUS_MODE && result.driving == SessionResult::Driving::None) {
                    result.driving = SessionResult::Driving::Autonomous;
                }
            }
            return true;
        });
    scorer.finish();
    missions.finish();
    noteMission(missions, result);
    if (start.startUs()) {
        result.driving = SessionResult::Driving::Autonomous; // a run was started, whatever came before
        result.startS = static_cast<double>(*start.startUs()) / 1e6;
    }
    result.gains = scorer.gains();
    result.wallError = scorer.total();
    result.problem = read.header ? QString() : QString::fromStdString(read.problem);
    return result;
}

void SessionResults::request(const QString &path)
{
    const QFileInfo file(path);
    const auto known = known_.constFind(path);
    if (known != known_.constEnd() && known->size == file.size() && known->modified == file.lastModified()) {
        emit resultReady(path, known->result);
        return;
    }
    if (!queue_.contains(path)) {
        queue_ << path;
    }
    readNext();
}

void SessionResults::readNext()
{
    if (reading_ || queue_.isEmpty()) {
        return;
    }
    reading_ = true;
    const QString path = queue_.takeFirst();
    const QFileInfo before(path);
    const qint64 size = before.size();
    const QDateTime modified = before.lastModified();
    readOffThread<SessionResult>(this, [path] { return readSessionResult(path); },
                                 [this, path, size, modified](const SessionResult &result) {
                                     reading_ = false;
                                     known_.insert(path, Known{size, modified, result});
                                     emit resultReady(path, result);
                                     readNext();
                                 });
}

} // namespace ronny::widgets
