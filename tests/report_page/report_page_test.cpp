// The report page drawn from real recordings of `ronny mission --record`:
// every text of it fits its place (PaintedPage::textsCut counts the ones
// that do not, and a file name too long for the page is counted), the
// words say "incomplete" for a recording cut during the mission and where
// a damaged one is damaged, and the page is white paper with the same
// pixels whatever the application's palette (light or dark).
#include <gtest/gtest.h>

#include <QGuiApplication>
#include <QPalette>
#include <fcntl.h>
#include <string>
#include <unistd.h>

#include "recording/record_stream.hpp"
#include "report_page/page_texts.hpp"
#include "report_page/recording_report.hpp"
#include "report_page/report_files.hpp"
#include "tests/support/process_runner.hpp"
#include "tests/support/recording_files.hpp"

using ronny::recording::testing::readBytes;
using ronny::recording::testing::scratchDirectory;
using ronny::recording::testing::writeBytes;
using ronny::report_page::PaintedPage;
using ronny::report_page::RecordingReport;

namespace {

RecordingReport reportOf(const std::string &path, const std::string &name)
{
    const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
    EXPECT_GE(fd, 0) << path;
    ronny::recording::RecordStream stream(ronny::recording::RecordStream::readingDescriptor(fd));
    RecordingReport made = ronny::report_page::reportOfRecording(stream, name, {}, "test");
    ::close(fd);
    return made;
}

std::string recordedMission(const std::string &dir, const char *maze)
{
    const std::string record = dir + "/" + maze + ".ronnyrec";
    const auto run = ronny::test::runProcess(
        {RONNY_CLI_PATH, "mission", "--maze", std::string(RONNY_MAZES_DIR) + "/" + maze + ".txt", "--record", record});
    EXPECT_EQ(run.exitStatus, 0) << run.err;
    return record;
}

PaintedPage paintedOf(const RecordingReport &made)
{
    PaintedPage painted;
    ronny::report_page::reportImage(made.report, made.path, &painted);
    return painted;
}

QString allTexts(const ronny::mission::Report &report)
{
    using namespace ronny::report_page;
    return (QStringList{headlineText(report), recordingText(report)} + figureTexts(report) + footerTexts(report))
        .join(u'\n');
}

} // namespace

TEST(ReportPage, EveryTextOfAWholeMissionFits)
{
    const std::string dir = scratchDirectory("report_page_fits");
    for (const char *maze : {"02-turns", "10-full-15x15", "07-loop-replan"}) {
        SCOPED_TRACE(maze);
        const RecordingReport made = reportOf(recordedMission(dir, maze), std::string(maze) + ".ronnyrec");
        ASSERT_TRUE(made.report.mission.has_value());
        const PaintedPage painted = paintedOf(made);
        EXPECT_EQ(painted.textsCut, 0) << allTexts(made.report).toStdString();
        EXPECT_EQ(painted.eventsNotShown, 0);
        EXPECT_TRUE(allTexts(made.report).startsWith(QStringLiteral("completed: score ")));
    }
}

TEST(ReportPage, AFileNameTooLongForThePageIsCountedAsCut)
{
    const std::string dir = scratchDirectory("report_page_long_name");
    const RecordingReport made = reportOf(recordedMission(dir, "01-straight"), std::string(240, 'x') + ".ronnyrec");
    EXPECT_EQ(paintedOf(made).textsCut, 1);
}

TEST(ReportPage, ACutRecordingSaysIncompleteAndADamagedOneWhere)
{
    const std::string dir = scratchDirectory("report_page_damage");
    std::vector<uint8_t> bytes = readBytes(recordedMission(dir, "02-turns"));
    std::vector<uint8_t> damaged = bytes;
    const std::size_t at = damaged.size() / 3;
    std::fill(damaged.begin() + at, damaged.begin() + at + 40, uint8_t{0xA5});
    writeBytes(dir + "/damaged.ronnyrec", damaged);
    bytes.resize(bytes.size() / 2);
    writeBytes(dir + "/cut.ronnyrec", bytes);

    const RecordingReport cut = reportOf(dir + "/cut.ronnyrec", "cut.ronnyrec");
    EXPECT_TRUE(ronny::report_page::headlineText(cut.report).startsWith(QStringLiteral("incomplete")))
        << ronny::report_page::headlineText(cut.report).toStdString();
    EXPECT_EQ(paintedOf(cut).textsCut, 0);

    const RecordingReport bad = reportOf(dir + "/damaged.ronnyrec", "damaged.ronnyrec");
    ASSERT_FALSE(bad.report.damage.empty());
    const QString damage =
        QStringLiteral("Damage: damaged at byte %1").arg(static_cast<qulonglong>(bad.report.damage.front().offset));
    EXPECT_TRUE(ronny::report_page::footerTexts(bad.report).join(u'\n').contains(damage))
        << ronny::report_page::footerTexts(bad.report).join(u'\n').toStdString();
    EXPECT_LE(bad.report.damage.front().offset, at);
    EXPECT_EQ(paintedOf(bad).textsCut, 0);
}

TEST(ReportPage, ThePageIsTheSamePaperInALightAndADarkPalette)
{
    const std::string dir = scratchDirectory("report_page_palette");
    const RecordingReport made = reportOf(recordedMission(dir, "02-turns"), "02-turns.ronnyrec");
    const QPalette original = QGuiApplication::palette();
    QPalette light(Qt::black, Qt::white);
    QPalette dark(QColor(0xee, 0xee, 0xee), QColor(0x30, 0x30, 0x30));
    dark.setColor(QPalette::Base, QColor(0x20, 0x20, 0x20));
    dark.setColor(QPalette::Text, QColor(0xee, 0xee, 0xee));
    dark.setColor(QPalette::WindowText, QColor(0xee, 0xee, 0xee));
    QGuiApplication::setPalette(light);
    const QImage onLight = ronny::report_page::reportImage(made.report, made.path);
    QGuiApplication::setPalette(dark);
    const QImage onDark = ronny::report_page::reportImage(made.report, made.path);
    QGuiApplication::setPalette(original);
    onDark.save(QStringLiteral(RONNY_TEST_OUTPUT_DIR "/report-dark-palette.png"));
    EXPECT_EQ(onLight, onDark);
    EXPECT_EQ(onDark.pixel(3, 3), qRgb(255, 255, 255));
    // Text is black on the paper: the headline's first letter has dark pixels.
    int darkPixels = 0;
    for (int y = 80; y < 110; ++y)
        for (int x = 70; x < 100; ++x)
            darkPixels += qGray(onDark.pixel(x, y)) < 60 ? 1 : 0;
    EXPECT_GT(darkPixels, 20);
}
