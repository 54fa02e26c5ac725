#include "report_page/report_files.hpp"

#include <QFile>
#include <QImageWriter>
#include <QPageSize>
#include <QPainter>
#include <QPdfWriter>
#include <cmath>

#include "report_page/page_layout.hpp"

namespace ronny::report_page {

namespace {

// Opens `file` for writing, with the reason in `error` when it cannot be.
bool openForWriting(QFile &file, QString *error)
{
    if (file.open(QIODevice::WriteOnly | QIODevice::Truncate))
        return true;
    *error = QStringLiteral("%1: cannot be written: %2").arg(file.fileName(), file.errorString());
    return false;
}

bool failWriting(QFile &file, const QString &why, QString *error)
{
    *error = QStringLiteral("%1: cannot be written: %2").arg(file.fileName(), why);
    file.close();
    file.remove();
    return false;
}

} // namespace

QImage reportImage(const mission::Report &report, const pose::PoseTrack &path, PaintedPage *painted)
{
    QImage image(kPageSize, QImage::Format_RGB32);
    const int dotsPerMetre = static_cast<int>(std::lround(kPageDpi / 0.0254));
    image.setDotsPerMeterX(dotsPerMetre);
    image.setDotsPerMeterY(dotsPerMetre);
    QPainter painter(&image);
    const PaintedPage result = paintReport(painter, report, path);
    if (painted)
        *painted = result;
    return image;
}

bool writeReportPng(const QImage &page, const QString &fileName, QString *error)
{
    QFile file(fileName);
    if (!openForWriting(file, error))
        return false;
    QImageWriter writer(&file, "png");
    if (!writer.write(page))
        return failWriting(file, writer.errorString(), error);
    if (!file.flush())
        return failWriting(file, file.errorString(), error);
    return true;
}

bool writeReportPdf(const mission::Report &report, const pose::PoseTrack &path, const QString &fileName,
                    QString *error)
{
    QFile file(fileName);
    if (!openForWriting(file, error))
        return false;
    {
        QPdfWriter writer(&file);
        writer.setPageSize(QPageSize(QPageSize::A4));
        writer.setPageMargins(QMarginsF(0, 0, 0, 0));
        writer.setResolution(kPageDpi);
        writer.setTitle(QStringLiteral("Ronny mission report"));
        writer.setCreator(QStringLiteral("ronny %1").arg(QString::fromStdString(report.reportVersion)));
        QPainter painter;
        if (!painter.begin(&writer))
            return failWriting(file, QStringLiteral("no PDF could be started"), error);
        paintReport(painter, report, path);
        painter.end();
    }
    if (!file.flush() || file.error() != QFileDevice::NoError)
        return failWriting(file, file.errorString(), error);
    return true;
}

} // namespace ronny::report_page
