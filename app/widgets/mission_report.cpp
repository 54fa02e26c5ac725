#include "widgets/mission_report.hpp"

#include <QFile>
#include <QFileInfo>
#include <fcntl.h>
#include <unistd.h>

#include "recording/record_stream.hpp"
#include "recording/side_files.hpp"
#include "report_page/recording_report.hpp"
#include "report_page/report_files.hpp"
#include "version/ronny_version.h"
#include "widgets/off_thread.hpp"

namespace ronny::widgets {

QString reportFileBeside(const QString &recording, const char *suffix)
{
    return QString::fromStdString(
        recording::sideFilePath(recording.toStdString(), std::string("report.") + suffix));
}

MadeReport makeAndSaveReport(const QString &recording, std::optional<int> squaresDrivable)
{
    MadeReport made;
    made.recording = recording;
    const int fd = ::open(QFile::encodeName(recording).constData(), O_RDONLY | O_CLOEXEC);
    if (fd < 0) {
        made.problem = MissionReporter::tr("%1 cannot be read").arg(recording);
        return made;
    }
    recording::RecordStream stream(recording::RecordStream::readingDescriptor(fd));
    report_page::ReportInputs inputs;
    inputs.squaresDrivable = squaresDrivable;
    const report_page::RecordingReport report = report_page::reportOfRecording(
        stream, QFileInfo(recording).fileName().toStdString(), inputs, RONNY_VERSION);
    ::close(fd);
    if (!report.followed.header) {
        made.problem = MissionReporter::tr("%1 is not a readable recording").arg(recording);
        return made;
    }
    made.outcome = QString::fromStdString(report.report.outcome());
    report_page::PaintedPage painted;
    made.page = report_page::reportImage(report.report, report.path, &painted);
    made.textsCut = painted.textsCut;
    const QString png = reportFileBeside(recording, "png");
    const QString pdf = reportFileBeside(recording, "pdf");
    QString error;
    if (report_page::writeReportPng(made.page, png, &error))
        made.saved << png;
    else
        made.problem = error;
    if (report_page::writeReportPdf(report.report, report.path, pdf, &error))
        made.saved << pdf;
    else
        made.problem = error;
    return made;
}

MissionReporter::MissionReporter(QObject *parent) : QObject(parent) {}

void MissionReporter::makeReport(const QString &recording, std::optional<int> squaresDrivable)
{
    ++pending_;
    readOffThread<MadeReport>(
        this, [recording, squaresDrivable] { return makeAndSaveReport(recording, squaresDrivable); },
        [this](MadeReport made) {
            --pending_;
            last_ = std::move(made);
            emit reportMade(last_);
        });
}

} // namespace ronny::widgets
