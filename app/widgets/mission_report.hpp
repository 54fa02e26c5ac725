// The mission report of a recording in the station: read off the GUI
// thread (report_page::reportOfRecording, as `ronny report` reads it), saved
// beside the recording as its side files NAME.ronnyrec.report.png and
// NAME.ronnyrec.report.pdf (recording/side_files.hpp), and handed to the
// window to show (MissionReportWindow). The station makes one when a
// mission of the live session ends and when the user asks for the
// recording being written or replayed (app/station/mission_reports.hpp).
#ifndef RONNY_WIDGETS_MISSION_REPORT_HPP
#define RONNY_WIDGETS_MISSION_REPORT_HPP

#include <QImage>
#include <QObject>
#include <QString>
#include <QStringList>
#include <optional>

namespace ronny::widgets {

struct MadeReport {
    QString recording; // the file it is of
    QStringList saved; // the files written beside it
    QString problem;   // why it could not be read or saved (empty: none)
    QString outcome;   // "completed", "incomplete", ...
    QImage page;       // the page as drawn (null when nothing could be read)
    int textsCut = 0;  // texts that did not fit the page
};

// NAME.ronnyrec.report.png (`suffix` "png") beside NAME.ronnyrec.
QString reportFileBeside(const QString &recording, const char *suffix);

// Reads `recording` to its end and saves its report beside it, here and
// now (what MissionReporter does on a thread of its own).
MadeReport makeAndSaveReport(const QString &recording, std::optional<int> squaresDrivable);

class MissionReporter : public QObject {
    Q_OBJECT
public:
    explicit MissionReporter(QObject *parent = nullptr);

    // Reads `recording` on a thread of its own and saves its report beside
    // it; `squaresDrivable` is the maze's when the station knows it.
    // reportMade() follows.
    void makeReport(const QString &recording, std::optional<int> squaresDrivable);
    // The last report made (empty before the first).
    const MadeReport &lastReport() const { return last_; }
    bool busy() const { return pending_ > 0; }

signals:
    void reportMade(const ronny::widgets::MadeReport &report);

private:
    MadeReport last_;
    int pending_ = 0;
};

} // namespace ronny::widgets

#endif
