#include "widgets/mission_texts.hpp"

#include <QCoreApplication>
#include <QLocale>
#include <cmath>

namespace ronny::widgets {

namespace {

QString missionSecondsText(double seconds) { return QCoreApplication::translate("MissionTexts", "%1 s").arg(QLocale().toString(seconds, 'f', 1)); }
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
    return running ? QCoreApplication::translate("MissionTexts", "%1 so far").arg(missionSecondsText(*seconds)) : missionSecondsText(*seconds);
}

QString phaseWords(mission::Phase phase, mission::PhaseSource source)
{
    const QString words = QCoreApplication::translate("MissionPhase", mission::phaseText(phase));
    return source == mission::PhaseSource::Inferred ? QCoreApplication::translate("MissionTexts", "%1 (inferred)").arg(words) : words;
}

QString phaseWords(const mission::MissionStatus &status)
{
    if (!status.hasMission && status.phase == mission::Phase::IDLE &&
        status.source == mission::PhaseSource::Inferred) {
        return QCoreApplication::translate("MissionTexts", "no mission yet");
    }
    return phaseWords(status.phase, status.source);
}

QString scoreText(const mission::Score &score, mission::MissionResult result)
{
    if (score.completed) {
        return missionSecondsText(score.totalS);
    }
    const QString unfinished = QLocale().toString(mission::kOverTimeScoreS, 'f', 0);
    switch (result) {
    case mission::MissionResult::OverTime: return QCoreApplication::translate("MissionTexts", "%1 s (over 5 min)").arg(unfinished);
    case mission::MissionResult::Aborted: return QCoreApplication::translate("MissionTexts", "%1 s (aborted)").arg(unfinished);
    case mission::MissionResult::Finished: return QCoreApplication::translate("MissionTexts", "%1 s (not delivered)").arg(unfinished);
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
        return QCoreApplication::translate("MissionTexts", "%1 so far").arg(missionSecondsText(*status.scoreSoFarS));
    }
    return scoreText(status);
}

QString scoreBreakdown(const mission::Score &score, std::optional<double> mappingS, std::optional<double> rescueS)
{
    if (!score.completed) {
        return QCoreApplication::translate("MissionTexts", "mapping %1 + 3 x rescue %2; the rules score %3 s until both are known and within 5 minutes")
            .arg(durationText(mappingS), durationText(rescueS))
            .arg(QLocale().toString(mission::kOverTimeScoreS, 'f', 0));
    }
    return QCoreApplication::translate("MissionTexts", "mapping %1 + 3 x rescue %2 + penalties %3 - bonus %4")
        .arg(durationText(mappingS), durationText(rescueS), missionSecondsText(score.penaltiesS), missionSecondsText(score.bonusS));
}

QString squaresText(int explored, std::optional<int> drivable)
{
    return drivable ? QCoreApplication::translate("MissionTexts", "%1 of %2").arg(explored).arg(*drivable) : QString::number(explored);
}

QString yesNo(bool value) { return value ? QCoreApplication::translate("MissionTexts", "yes") : QCoreApplication::translate("MissionTexts", "no"); }

QString suppliesText(const mission::MissionStatus &status)
{
    if (status.suppliesDelivered) {
        return QCoreApplication::translate("MissionTexts", "delivered");
    }
    return status.suppliesPickedUp ? QCoreApplication::translate("MissionTexts", "picked up") : QCoreApplication::translate("MissionTexts", "no");
}

QString resultWords(mission::MissionResult result)
{
    switch (result) {
    case mission::MissionResult::Running: return QCoreApplication::translate("MissionTexts", "incomplete");
    case mission::MissionResult::Completed: return QCoreApplication::translate("MissionTexts", "completed");
    case mission::MissionResult::OverTime: return QCoreApplication::translate("MissionTexts", "over the time limit");
    case mission::MissionResult::Finished: return QCoreApplication::translate("MissionTexts", "finished without a delivery");
    case mission::MissionResult::Aborted: return QCoreApplication::translate("MissionTexts", "aborted");
    }
    return {};
}

} // namespace ronny::widgets
