// The station's mission reports: when a mission of a live session ends
// (model::MissionModel::missionEnded), the report of the session's
// recording is made off the GUI thread, saved beside it
// (NAME.ronnyrec.report.png and .pdf, widgets/mission_report.hpp), shown in
// the report window, and the status bar says where it was saved. Mission >
// Mission report shows the last one again, or makes one of the recording
// being written or replayed when there is none of it yet.
#ifndef RONNY_STATION_MISSION_REPORTS_HPP
#define RONNY_STATION_MISSION_REPORTS_HPP

#include <QObject>
#include <QPointer>
#include <QString>

#include "session/session.hpp"
#include "widgets/mission_report.hpp"
#include "widgets/mission_report_window.hpp"

class QStatusBar;

namespace ronny::station {

class MissionReports : public QObject {
    Q_OBJECT
public:
    // The recorder writes what it received within 20 ms; the report reads
    // the file this long after the mission's end, so the end is in it.
    static constexpr int kRecordingSettleMs = 300;

    MissionReports(session::Session &session, QWidget *window, QStatusBar *statusBar);

    // Mission > Mission report.
    void showReport();
    widgets::MissionReporter &reporter() { return reporter_; }
    // The report window, once a report was shown (nothing before).
    widgets::MissionReportWindow *reportWindow() const { return reportWindow_; }

private:
    void onMissionEnded();
    void onReportMade(const widgets::MadeReport &report);
    // The recording the session writes, else the one it replays.
    QString currentRecording() const;

    session::Session &session_;
    QWidget *window_;
    QStatusBar *statusBar_;
    widgets::MissionReporter reporter_;
    QPointer<widgets::MissionReportWindow> reportWindow_;
};

} // namespace ronny::station

#endif
