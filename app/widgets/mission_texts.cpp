#include "widgets/mission_texts.hpp"

#include <QCoreApplication>
#include <cmath>

namespace ronny::widgets {

namespace {
QString missionTr(const char *text) { return QCoreApplication::translate("ronny::widgets::MissionTexts", text); }

QString missionSecondsText(double seconds) { return missionTr("%1 s").arg(seconds, 0, 'f', 1); }
} // namespace

QString clockText(std::optional<double> seconds)
{
    if (!seconds) {
        return QStringLiteral("-");
    }
    return clockText(static_cast<uint64_t>(std::max(0.0, *seconds) * 1e6 + 0.5));
}

QString durationText(std::optional<double> seconds, bool running)
{
    if (!seconds) {
        return QStringLiteral("-");
    }
    return running ? missionTr("%1 so far").arg(missionSecondsText(*seconds)) : missionSecondsText(*seconds);
}

QString phaseWords(mission::Phase phase, mission::PhaseSource source)
{
    const QString words = QString::fromUtf8(mission::phaseText(phase));
    return source == mission::PhaseSource::Inferred ? missionTr("%1 (inferred)").arg(words) : words;
}

QString phaseWords(const mission::MissionStatus &status)
{
    if (!status.hasMission && status.phase == mission::Phase::IDLE &&
        status.source == mission::PhaseSource::Inferred) {
        return missionTr("no mission yet");
    }
    return phaseWords(status.phase, status.source);
}

QString scoreText(const mission::Score &score, mission::MissionResult result)
{
    if (score.completed) {
        return missionSecondsText(score.totalS);
    }
    const QString unfinished = QString::number(mission::kOverTimeScoreS, 'f', 0);
    switch (result) {
    case mission::MissionResult::OverTime: return missionTr("%1 s (over 5 min)").arg(unfinished);
    case mission::MissionResult::Aborted: return missionTr("%1 s (aborted)").arg(unfinished);
    case mission::MissionResult::Finished: return missionTr("%1 s (not delivered)").arg(unfinished);
    case mission::MissionResult::Completed:
    case mission::MissionResult::Running: break;
    }
    return QStringLiteral("-"); // under way: no score yet
}

QString scoreText(const mission::MissionStatus &status)
{
    if (!status.hasMission) {
        return QStringLiteral("-");
    }
    return scoreText(status.score, status.result);
}

QString runningScoreText(const mission::MissionStatus &status)
{
    if (!status.scoreSoFarS) {
        return QStringLiteral("-");
    }
    if (status.result == mission::MissionResult::Running) {
        return missionTr("%1 so far").arg(missionSecondsText(*status.scoreSoFarS));
    }
    return scoreText(status);
}

QString scoreBreakdown(const mission::Score &score, std::optional<double> mappingS, std::optional<double> rescueS)
{
    if (!score.completed) {
        return missionTr("mapping %1 + 3 x rescue %2; the rules score %3 s until both are known and within 5 minutes")
            .arg(durationText(mappingS), durationText(rescueS))
            .arg(mission::kOverTimeScoreS, 0, 'f', 0);
    }
    return missionTr("mapping %1 + 3 x rescue %2 + penalties %3 - bonus %4")
        .arg(durationText(mappingS), durationText(rescueS), missionSecondsText(score.penaltiesS), missionSecondsText(score.bonusS));
}

QString squaresText(int explored, std::optional<int> drivable)
{
    return drivable ? missionTr("%1 of %2").arg(explored).arg(*drivable) : QString::number(explored);
}

QString yesNo(bool value) { return value ? missionTr("yes") : missionTr("no"); }

QString suppliesText(const mission::MissionStatus &status)
{
    if (status.suppliesDelivered) {
        return missionTr("delivered");
    }
    return status.suppliesPickedUp ? missionTr("picked up") : missionTr("no");
}

QString resultWords(mission::MissionResult result)
{
    switch (result) {
    case mission::MissionResult::Running: return missionTr("incomplete");
    case mission::MissionResult::Completed: return missionTr("completed");
    case mission::MissionResult::OverTime: return missionTr("over the time limit");
    case mission::MissionResult::Finished: return missionTr("finished without a delivery");
    case mission::MissionResult::Aborted: return missionTr("aborted");
    }
    return {};
}

} // namespace ronny::widgets
