// Tuning runs on the simulated robot as a team makes them at the track: a
// run with the firmware's gains, then one with KP doubled (typed into the
// tuning panel and sent), each started with the robot's start button and
// recorded; the tuning panel scores each straight as it ends; the two
// recordings picked in the session list and compared show both runs side by
// side, their gains in the legend, and KP doubled scores a smaller error
// and more crossings; the overlay saves as PNG and CSV.
#include <QDir>
#include <QFile>
#include <QImage>
#include <QSignalSpy>
#include <QTest>
#include <gtest/gtest.h>

#include "link/sim_link.hpp"
#include "station/main_window.hpp"
#include "tests/support/event_loop.hpp"
#include "tests/support/temporary_settings.hpp"
#include "tests/support/test_home.hpp"

using namespace ronny;
using namespace ronny::station;
using namespace ronny::test;
using namespace ronny::widgets;

namespace {
// Simulated seconds per wall-clock second, within what the simulator keeps
// up with on a loaded machine (the sanitizer build reaches about 3.5 alone):
// the link's clock, and so the recording's, is the wall clock's, and a
// simulator behind its speed delivers readings in bursts.
constexpr double kSimSpeed = 3;
// A run: this far driven, about 20 s of the robot's driving and four long
// straights in this maze.
constexpr qint64 kRunMm = 12'000;

class TestRuns : public ::testing::Test {
protected:
    void SetUp() override
    {
        folder = home.folder(QStringLiteral("sessions"));
        window = std::make_unique<MainWindow>(settings.settings());
        window->resize(1280, 720);
        window->show();
        window->session().setRecordingDirectory(folder);
    }

    // Opens the simulated robot, sends KP (typed and sent, as a user does)
    // unless it is the default, presses start and lets it drive kRunUs.
    QString run(const QString &kp)
    {
        EXPECT_TRUE(window->session().openSimulation(QStringLiteral(RONNY_TEST_MAZE_DIR "/09-goal-far.txt")));
        window->session().simulation()->setSpeed(kSimSpeed);
        TuningPanel *panel = window->tuningPanel();
        EXPECT_TRUE(waitUntil([&] { return panel->kpField()->robotLabel()->text() == QStringLiteral("robot: 3200"); }, 5000));
        if (kp != QStringLiteral("3200")) {
            QLineEdit *field = panel->kpField()->edit();
            field->setFocus();
            field->selectAll();
            QTest::keyClicks(field, kp);
            QTest::mouseClick(panel->kpField()->sendButton(), Qt::LeftButton);
            EXPECT_TRUE(waitUntil([&] { return panel->kpField()->robotLabel()->text() == QStringLiteral("robot: ") + kp; }, 5000));
        }
        window->simControls()->modeSwitch()->setCurrentIndex(0); // autonomous
        QTest::mouseClick(window->simControls()->startButton(), Qt::LeftButton);
        const model::RobotState &robot = window->session().models().robot();
        EXPECT_TRUE(waitUntil([&] { return robot.totalDistanceMm() >= kRunMm; }, 30000)) << robot.totalDistanceMm();
        const QString recording = window->session().recordingPath();
        QTest::mouseClick(window->connectionBar()->closeButton(), Qt::LeftButton);
        spin(1100); // the next recording gets a second of its own in its name
        return recording;
    }

    void pick(const QString &path, Qt::KeyboardModifiers modifiers)
    {
        SessionList *list = window->sessionList();
        const QModelIndex index = list->model()->index(list->model()->rowOf(path), SessionTableModel::Started);
        QTest::mouseClick(list->table()->viewport(), Qt::LeftButton, modifiers, list->table()->visualRect(index).center());
    }

    TestHome home;
    QString folder;
    TemporarySettings settings;
    std::unique_ptr<MainWindow> window;
};

int pixelsOf(const QImage &image, const QColor &colour)
{
    int count = 0;
    for (int y = 0; y < image.height(); ++y) {
        for (int x = 0; x < image.width(); ++x) {
            count += image.pixelColor(x, y) == colour ? 1 : 0;
        }
    }
    return count;
}
} // namespace

TEST_F(TestRuns, KpDoubledScoresASmallerErrorWithMoreCrossingsAndTheOverlayShowsBoth)
{
    const QString standard = run(QStringLiteral("3200"));
    const QString doubled = run(QStringLiteral("6400"));
    ASSERT_NE(standard, doubled);
    // The tuning panel scored the second run's straights as they ended (the
    // one it was on when the link closed is scored in the recording only).
    TestRunView *view = window->tuningPanel()->testRun();
    EXPECT_GE(view->table()->rowCount(), 2);
    EXPECT_EQ(view->table()->item(0, TestRunView::Gains)->text(), QStringLiteral("KP 6400, KD 4640, trim 4"));
    EXPECT_TRUE(view->totalsText().startsWith(QStringLiteral("KP 6400, KD 4640, trim 4: RMS "))) << view->totalsText().toStdString();

    // Both picked in the list and compared.
    window->dock(QStringLiteral("sessions"))->raise();
    SessionList *list = window->sessionList();
    ASSERT_TRUE(waitUntil([&] { return list->model()->rowOf(standard) >= 0 && list->model()->rowOf(doubled) >= 0; }));
    pick(standard, Qt::NoModifier);
    pick(doubled, Qt::ControlModifier);
    QTest::mouseClick(list->compareButton(), Qt::LeftButton);
    RunOverlay *overlay = window->runOverlay();
    ASSERT_NE(overlay, nullptr);
    QSignalSpy loaded(overlay, &RunOverlay::loaded);
    ASSERT_TRUE(waitUntil([&] { return !loaded.isEmpty() || overlay->plot()->runs().size() == 2; }, 10000));
    ASSERT_EQ(overlay->plot()->runs().size(), 2);
    const QStringList legend = overlay->legend();
    // Newest first in the list: the doubled run, then the default one.
    EXPECT_TRUE(legend[0].startsWith(QFileInfo(doubled).fileName() + QStringLiteral(" \u00b7 KP 6400, KD 4640, trim 4 \u00b7 RMS ")))
        << legend[0].toStdString();
    EXPECT_TRUE(legend[1].startsWith(QFileInfo(standard).fileName() + QStringLiteral(" \u00b7 KP 3200, KD 4640, trim 4 \u00b7 RMS ")))
        << legend[1].toStdString();
    const runscore::RunTrace &stiff = *overlay->plot()->runs()[0].trace;
    const runscore::RunTrace &soft = *overlay->plot()->runs()[1].trace;
    ASSERT_TRUE(stiff.startUs && soft.startUs) << "both aligned at their start button";
    ASSERT_GE(soft.score.stretches(), 3);
    ASSERT_GE(stiff.score.stretches(), 3);
    ASSERT_GT(soft.score.lengthMm(), 6000);
    std::printf("KP 3200: %s\nKP 6400: %s\n", qPrintable(legend[1]), qPrintable(legend[0]));
    // The direction here; the sizes in tests/runscore/simulated_runs_test.cpp,
    // whose simulator runs in its own time. Here the simulator runs against
    // the wall clock beside the whole window, and on a loaded machine (the
    // test command's sanitizer build, with the release build compiling
    // beside it) the RMS ratio came out 0.87 and 0.94 where a quiet run
    // gives about 0.6.
    EXPECT_LT(stiff.score.rmsMm(), soft.score.rmsMm());
    EXPECT_GT(stiff.score.crossingsPerMetre(), 1.3 * soft.score.crossingsPerMetre());

    // The overlay as an image: both runs' colours are drawn.
    const QString png = QDir(home.path()).filePath(QStringLiteral("runs.png"));
    QString error;
    ASSERT_TRUE(overlay->exportPng(png, &error)) << error.toStdString();
    const QImage image(png);
    ASSERT_FALSE(image.isNull());
    EXPECT_GT(pixelsOf(image, overlay->plot()->runs()[0].colour), 200);
    EXPECT_GT(pixelsOf(image, overlay->plot()->runs()[1].colour), 200);
    image.save(QStringLiteral(RONNY_TEST_OUTPUT_DIR "/runs-side-by-side.png"));
    // And as CSV: a row per reading of each run with its gains.
    const QString csv = QDir(home.path()).filePath(QStringLiteral("runs.csv"));
    ASSERT_TRUE(overlay->exportCsv(csv, &error)) << error.toStdString();
    QFile file(csv);
    ASSERT_TRUE(file.open(QIODevice::ReadOnly));
    const QStringList rows = QString::fromUtf8(file.readAll()).split(QLatin1Char('\n'), Qt::SkipEmptyParts);
    EXPECT_EQ(rows.size(), 1 + static_cast<qsizetype>(stiff.points.size() + soft.points.size()));
    EXPECT_TRUE(rows[1].startsWith(QStringLiteral("1,%1,6400,4640,4,").arg(QFileInfo(doubled).fileName())));
    EXPECT_TRUE(rows.back().startsWith(QStringLiteral("2,%1,3200,4640,4,").arg(QFileInfo(standard).fileName())));
}
