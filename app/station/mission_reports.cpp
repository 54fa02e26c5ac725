#include "station/mission_reports.hpp"

#include <QDir>
#include <QStatusBar>
#include <QTimer>

#include "link/replay_link.hpp"
#include "model/mission_model.hpp"

namespace ronny::station {

MissionReports::MissionReports(session::Session &session, QWidget *window, QStatusBar *statusBar)
    : QObject(window), session_(session), window_(window), statusBar_(statusBar)
{
    connect(&session_.models().mission(), &model::MissionModel::missionEnded, this, &MissionReports::onMissionEnded);
    connect(&reporter_, &widgets::MissionReporter::reportMade, this, &MissionReports::onReportMade);
}

QString MissionReports::currentRecording() const
{
    if (const link::ReplayLink *replay = session_.replay())
        return replay->path();
    return session_.recordingPath();
}

void MissionReports::onMissionEnded()
{
    // A replay's missions end again as it plays: their reports are made on
    // request only. A live session not recorded has no file to report.
    const QString recording = session_.recordingPath();
    if (session_.replay() || recording.isEmpty())
        return;
    const std::optional<int> drivable = session_.models().mission().tracker().squaresDrivable();
    QTimer::singleShot(kRecordingSettleMs, this, [this, recording, drivable] {
        reporter_.makeReport(recording, drivable);
    });
}

void MissionReports::showReport()
{
    const QString recording = currentRecording();
    const widgets::MadeReport &last = reporter_.lastReport();
    // A replayed file does not change: its report, once made, stands. A
    // live recording grows: its report is made afresh, of what it holds now.
    const bool lastStands = recording.isEmpty() || (session_.replay() && last.recording == recording);
    if (lastStands && !last.recording.isEmpty()) {
        onReportMade(last);
        return;
    }
    if (recording.isEmpty()) {
        statusBar_->showMessage(tr("No mission report: nothing is recorded or replayed."), 5000);
        return;
    }
    statusBar_->showMessage(tr("Making the mission report of %1...").arg(QDir::toNativeSeparators(recording)));
    reporter_.makeReport(recording, session_.models().mission().tracker().squaresDrivable());
}

void MissionReports::onReportMade(const widgets::MadeReport &report)
{
    if (!reportWindow_)
        reportWindow_ = new widgets::MissionReportWindow(window_);
    reportWindow_->showReport(report);
    reportWindow_->show();
    reportWindow_->raise();
    if (!report.problem.isEmpty()) {
        statusBar_->showMessage(tr("Mission report: %1").arg(report.problem));
        return;
    }
    statusBar_->showMessage(tr("Mission report (%1) saved: %2")
                                .arg(report.outcome, QDir::toNativeSeparators(report.saved.join(QStringLiteral(", ")))));
}

} // namespace ronny::station
