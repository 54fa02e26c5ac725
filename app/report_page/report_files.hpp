// The report page as files: a PNG of kPageSize pixels (150 dpi) and a
// one-page A4 PDF, both drawn by paintReport. A file that cannot be written
// gives false and the reason ("cannot be written: Permission denied");
// nothing half-written is left behind. Needs a QGuiApplication (fonts).
#ifndef RONNY_REPORT_PAGE_REPORT_FILES_HPP
#define RONNY_REPORT_PAGE_REPORT_FILES_HPP

#include <QImage>
#include <QString>

#include "mission/report.hpp"
#include "pose/pose_track.hpp"
#include "report_page/report_painter.hpp"

namespace ronny::report_page {

// The page as an image, and what painting it found.
QImage reportImage(const mission::Report &report, const pose::PoseTrack &path, PaintedPage *painted = nullptr);

bool writeReportPng(const QImage &page, const QString &file, QString *error);
bool writeReportPdf(const mission::Report &report, const pose::PoseTrack &path, const QString &file,
                    QString *error);

} // namespace ronny::report_page

#endif
