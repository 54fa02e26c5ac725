// The station's mission report: a simulated mission in the window, recorded
// into a session folder, ends; the report of its recording is saved beside
// it (NAME.ronnyrec.report.png and .pdf), shown in the report window, and
// the status bar says where. Mission > Mission report shows it again.
#include <QFile>
#include <QImage>
#include <QMenuBar>
#include <QStatusBar>
#include <QTemporaryDir>
#include <gtest/gtest.h>

#include "link/sim_link.hpp"
#include "report_page/page_layout.hpp"
#include "station/main_window.hpp"
#include "tests/support/event_loop.hpp"
#include "tests/support/temporary_settings.hpp"

using namespace ronny::station;
using namespace ronny::test;

namespace {

QAction *missionReportAction(MainWindow &window)
{
    for (QAction *action : window.menuBar()->findChildren<QAction *>()) {
        if (action->text() == QStringLiteral("Mission &report"))
            return action;
    }
    return nullptr;
}

int onePdfPages(const QByteArray &pdf)
{
    return static_cast<int>(pdf.count("/Type /Page")) - static_cast<int>(pdf.count("/Type /Pages"));
}

} // namespace

TEST(MissionReport, TheStationSavesTheReportBesideTheRecordingAtTheMissionsEnd)
{
    QTemporaryDir sessions;
    TemporarySettings settings;
    MainWindow window(settings.settings());
    window.session().setRecordingDirectory(sessions.path());
    window.show();
    ASSERT_TRUE(window.session().openSimulation(QStringLiteral(RONNY_TEST_MAZE_DIR "/01-straight.txt")));
    auto *sim = qobject_cast<ronny::link::SimLink *>(window.session().link());
    ASSERT_NE(sim, nullptr);
    sim->setSpeed(40);
    window.startSimulatedMission();
    MissionReports &reports = *window.missionReports();
    ASSERT_TRUE(waitUntil([&] { return !reports.reporter().lastReport().recording.isEmpty(); }, 120000))
        << "mission state " << sim->missionState().toStdString();

    const ronny::widgets::MadeReport &made = reports.reporter().lastReport();
    const QString recording = window.session().recordingPath();
    ASSERT_FALSE(recording.isEmpty());
    EXPECT_EQ(made.recording, recording);
    EXPECT_TRUE(made.problem.isEmpty()) << made.problem.toStdString();
    EXPECT_EQ(made.outcome, QStringLiteral("completed"));
    EXPECT_EQ(made.textsCut, 0);
    const QString png = recording + QStringLiteral(".report.png");
    const QString pdf = recording + QStringLiteral(".report.pdf");
    EXPECT_EQ(made.saved, QStringList({png, pdf}));
    const QImage page(png, "PNG");
    EXPECT_EQ(page.size(), ronny::report_page::kPageSize);
    QFile pdfFile(pdf);
    ASSERT_TRUE(pdfFile.open(QIODevice::ReadOnly));
    const QByteArray pdfBytes = pdfFile.readAll();
    EXPECT_TRUE(pdfBytes.startsWith("%PDF-"));
    EXPECT_EQ(onePdfPages(pdfBytes), 1);

    // Shown, and the status bar says where it went.
    ASSERT_NE(reports.reportWindow(), nullptr);
    EXPECT_TRUE(reports.reportWindow()->isVisible());
    EXPECT_EQ(reports.reportWindow()->shownPage(), page);
    EXPECT_TRUE(window.statusBar()->currentMessage().contains(png)) << window.statusBar()->currentMessage().toStdString();
    EXPECT_TRUE(reports.reportWindow()->savedText().contains(pdf));
    // The page as wide as the window holds it, not a thumbnail.
    spin(50);
    EXPECT_GT(reports.reportWindow()->pageLabel()->width(), reports.reportWindow()->width() * 3 / 4);
    reports.reportWindow()->grab().save(QStringLiteral(RONNY_TEST_OUTPUT_DIR "/mission-report-window.png"));

    // Closed, then opened again from the menu: a fresh report of the live
    // recording, the same mission.
    reports.reportWindow()->close();
    QAction *again = missionReportAction(window);
    ASSERT_NE(again, nullptr);
    again->trigger();
    ASSERT_TRUE(waitUntil([&] { return reports.reportWindow()->isVisible(); }, 20000));
    EXPECT_EQ(reports.reporter().lastReport().outcome, QStringLiteral("completed"));
}

TEST(MissionReport, WithNothingRecordedTheMenuSaysSo)
{
    TemporarySettings settings;
    MainWindow window(settings.settings());
    window.show();
    QAction *report = missionReportAction(window);
    ASSERT_NE(report, nullptr);
    report->trigger();
    EXPECT_EQ(window.missionReports()->reportWindow(), nullptr);
    EXPECT_TRUE(window.statusBar()->currentMessage().contains(QStringLiteral("nothing is recorded or replayed")))
        << window.statusBar()->currentMessage().toStdString();
}
