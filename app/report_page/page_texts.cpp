#include "report_page/page_texts.hpp"

#include <QFileInfo>
#include <algorithm>
#include <cmath>

#include "runscore/score_text.hpp"

namespace ronny::report_page {

namespace {

QString pageText(const std::string &text) { return QString::fromStdString(text); }

QString regulatorText(const mission::RegulatorSettings &settings)
{
    return QStringLiteral("KP %1, KD %2, trim %3")
        .arg(settings.kpByte * RONNY_GAIN_UNIT)
        .arg(settings.kdByte * RONNY_GAIN_UNIT)
        .arg(settings.trim);
}

QString scoreText(const mission::Score &score)
{
    if (!score.completed)
        return QStringLiteral("Score: %1 s (not completed within the rules)").arg(mission::kOverTimeScoreS, 0, 'f', 0);
    return QStringLiteral("Score: %1 = mapping + 3 x rescue + %2 s penalties - %3 s bonus")
        .arg(pageSeconds(score.totalS))
        .arg(score.penaltiesS, 0, 'f', 0)
        .arg(score.bonusS, 0, 'f', 0);
}

QString suppliesText(const mission::MissionStatus &status)
{
    if (status.suppliesDelivered)
        return QStringLiteral("left in the goal");
    return status.suppliesPickedUp ? QStringLiteral("picked up, not delivered") : QStringLiteral("not picked up");
}

QStringList regulatorTexts(const mission::Report &report)
{
    const mission::Mission &mission = *report.mission;
    QStringList lines;
    if (!mission.regulator) {
        lines << QStringLiteral("Regulator: not reported");
        return lines;
    }
    lines << QStringLiteral("Regulator in force: %1").arg(regulatorText(*mission.regulator));
    if (mission.regulatorAtStart && !(*mission.regulatorAtStart == *mission.regulator))
        lines << QStringLiteral("At the start: %1 (%2 changes)")
                     .arg(regulatorText(*mission.regulatorAtStart))
                     .arg(mission.regulatorChanges);
    return lines;
}

} // namespace

QString pageSeconds(std::optional<double> seconds)
{
    return seconds ? QStringLiteral("%1 s").arg(*seconds, 0, 'f', 1) : QStringLiteral("-");
}

QString headlineText(const mission::Report &report)
{
    if (!report.mission)
        return QStringLiteral("No mission in this recording");
    const mission::Score &score = report.status.score;
    const QString outcome = pageText(report.outcome()).replace(u'_', u' ');
    if (report.result == mission::MissionResult::Running)
        return QStringLiteral("incomplete: the recording ends during the mission (score %1 s)")
            .arg(mission::kOverTimeScoreS, 0, 'f', 0);
    if (score.completed)
        return QStringLiteral("%1: score %2").arg(outcome, pageSeconds(score.totalS));
    return QStringLiteral("%1: score %2 s").arg(outcome).arg(mission::kOverTimeScoreS, 0, 'f', 0);
}

// The recording by its file's name: the folder it was read from is this
// computer's and would crowd the line.
QString recordingText(const mission::Report &report)
{
    return QStringLiteral("%1 - %2 link, %3 dialect - started %4 - %5 long")
        .arg(QFileInfo(pageText(report.file)).fileName(), report.link.empty() ? QStringLiteral("unknown") : pageText(report.link),
             report.dialect == RONNY_DIALECT_2015 ? QStringLiteral("2015") : QStringLiteral("standard"),
             report.startTime.empty() ? QStringLiteral("?") : pageText(report.startTime), pageSeconds(report.lengthS));
}

QStringList figureTexts(const mission::Report &report)
{
    QStringList lines;
    if (!report.mission) {
        lines << QStringLiteral("Suspect frames: %1, decoder errors: %2").arg(report.suspectFrames).arg(report.decoderErrors);
        return lines;
    }
    const mission::Mission &mission = *report.mission;
    const mission::MissionStatus &status = report.status;
    lines << QStringLiteral("Phase: %1 (%2)")
                 .arg(QString::fromUtf8(mission::phaseText(status.phase)),
                      QString::fromUtf8(mission::sourceName(report.phaseSource)));
    lines << QStringLiteral("Mission clock: %1").arg(pageSeconds(status.clockS));
    lines << QStringLiteral("Mapping time: %1").arg(pageSeconds(report.mappingTimeS));
    lines << QStringLiteral("Rescue time: %1").arg(pageSeconds(report.rescueTimeS));
    lines << scoreText(status.score);
    lines << QStringLiteral("Goal found: %1").arg(status.goalFound ? QStringLiteral("yes") : QStringLiteral("no"));
    lines << QStringLiteral("Supplies: %1").arg(suppliesText(status));
    lines << QStringLiteral("Squares explored: %1%2")
                 .arg(status.squaresExplored)
                 .arg(status.squaresDrivable ? QStringLiteral(" of %1").arg(*status.squaresDrivable) : QString());
    lines << QStringLiteral("Distance driven: %1 m").arg(mission.distanceMm / 1000.0, 0, 'f', 2);
    lines << QStringLiteral("Collisions: %1").arg(mission.collisions);
    lines << QStringLiteral("Suspect frames: %1, decoder errors: %2, link silences: %3")
                 .arg(report.suspectFrames)
                 .arg(report.decoderErrors)
                 .arg(report.linkSilences);
    lines << regulatorTexts(report);
    lines << QStringLiteral("Wall following: %1").arg(pageText(runscore::describeRun(report.wallFollowing)));
    return lines;
}

std::vector<EventLine> eventLines(const mission::Report &report)
{
    std::vector<mission::TimelineEvent> events = report.events;
    std::stable_sort(events.begin(), events.end(), [](const mission::TimelineEvent &a, const mission::TimelineEvent &b) {
        return a.timeUs < b.timeUs;
    });
    std::vector<EventLine> lines;
    for (const mission::TimelineEvent &event : events) {
        QString text = QStringLiteral("%1 s  %2").arg(static_cast<double>(event.timeUs) / 1e6, 0, 'f', 1).arg(pageText(event.text));
        if (event.count > 1)
            text += QStringLiteral(" (%1 times)").arg(event.count);
        lines.push_back({event.kind, text});
    }
    return lines;
}

QStringList footerTexts(const mission::Report &report)
{
    QStringList lines;
    lines << QStringLiteral("Recorded by ronny %1; this report by ronny %2; firmware %3.")
                 .arg(report.stationVersion.empty() ? QStringLiteral("?") : pageText(report.stationVersion),
                      pageText(report.reportVersion),
                      report.firmwareVersion ? pageText(*report.firmwareVersion)
                                             : QStringLiteral("not reported (a real robot does not say)"));
    // The first stretches the parser kept, then how many more.
    constexpr std::size_t kDamageLines = 3;
    for (std::size_t i = 0; i < std::min(report.damage.size(), kDamageLines); ++i)
        lines << QStringLiteral("Damage: %1").arg(pageText(recording::describe(report.damage[i])));
    if (report.damageCount > std::min<uint64_t>(report.damage.size(), kDamageLines))
        lines << QStringLiteral("Damage: %1 more stretches (ronny report --json lists them)")
                     .arg(report.damageCount - std::min<uint64_t>(report.damage.size(), kDamageLines));
    if (report.readFailed)
        lines << QStringLiteral("The recording could not be read to its end: this report is of what was read.");
    return lines;
}

} // namespace ronny::report_page
