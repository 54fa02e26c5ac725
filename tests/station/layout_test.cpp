// The window on laptop and desk screens (offscreen platform): at 1024x600,
// 1280x720 and 1920x1080 the teleop pad with its Stop, the sensors, tuning,
// the plot, the status bar and, during a replay, the replay controls lie
// fully inside the window; the window may be made that small; at 1920x1080
// the map and the plot get the space; no label is cut (a text that does not
// fit is elided on purpose, with all of it in the tooltip; the map's hover
// text fits whole; the robot drawing's texts lie apart). Each size leaves a
// screenshot in the tests' output folder of the build tree (layout-WxH.png).
#include <QDockWidget>
#include <QGuiApplication>
#include <QLabel>
#include <QMenuBar>
#include <QScreen>
#include <QStatusBar>
#include <QTabBar>
#include <QTest>
#include <gtest/gtest.h>

#include "station/dock_arrangement.hpp"
#include "station/main_window.hpp"
#include "tests/support/event_loop.hpp"
#include "tests/support/scanned_replay.hpp"
#include "tests/support/temporary_settings.hpp"
#include "tests/support/window_checks.hpp"
#include "widgets/elided_label.hpp"

using namespace ronny::station;
using namespace ronny::test;

namespace {

// A new window (no saved layout) shown at `size`, laid out.
std::unique_ptr<MainWindow> shownWindow(TemporarySettings &settings, QSize size)
{
    auto window = std::make_unique<MainWindow>(settings.settings());
    window->resize(size);
    window->show();
    EXPECT_TRUE(waitUntil([&window, size] { return window->size() == size; }));
    spin(100); // the default dock sizes come with the first show
    return window;
}

// Clicks the tab of the dock `name`, as a person switches tabs (a dock
// without a tab group is shown already).
void clickDockTab(MainWindow &window, const char *name)
{
    int index = -1;
    QTabBar *bar = dockTabBar(window, window.dock(QString::fromLatin1(name)), &index);
    if (bar) {
        QTest::mouseClick(bar, Qt::LeftButton, {}, bar->tabRect(index).center());
    }
    spin(20);
}

class WindowAtSize : public ::testing::TestWithParam<QSize> {
protected:
    void SetUp() override { window = shownWindow(settings, GetParam()); }
    void TearDown() override
    {
        const QString name = QStringLiteral(RONNY_TEST_OUTPUT_DIR "/layout-%1x%2.png")
                                 .arg(GetParam().width())
                                 .arg(GetParam().height());
        EXPECT_TRUE(window->grab().save(name)) << name.toStdString();
        window.reset();
    }
    TemporarySettings settings;
    std::unique_ptr<MainWindow> window;
};

} // namespace

TEST_P(WindowAtSize, EveryPanelLiesInsideTheWindow)
{
    const QSize minimum = window->minimumSizeHint().expandedTo(window->minimumSize());
    EXPECT_LE(minimum.width(), 1024);
    EXPECT_LE(minimum.height(), 600);
    EXPECT_TRUE(fullyShown(window->teleopPad()->stopButton(), window.get(), "the Stop button"));
    EXPECT_TRUE(fullyShown(window->dock(QStringLiteral("teleop")), window.get(), "the teleop dock"));
    EXPECT_TRUE(fullyShown(window->statusBar(), window.get(), "the status bar"));
    EXPECT_TRUE(fullyShown(window->linkStatusBar(), window.get(), "the link status"));
    EXPECT_TRUE(fullyShown(window->mapPanel()->view(), window.get(), "the map"));
    EXPECT_TRUE(fullyShown(window->connectionBar()->openButton(), window.get(), "the Open button"));
    // Each dock, raised in its tab group where it has one (a laptop's
    // single column tabs the sensors with the plot and the rest).
    const std::pair<const char *, QWidget *> docks[] = {
        {"sensors", window->sensorPanel()->drawing()},
        {"sensor-history", window->sensorPlotPanel()->plot()},
        {"tuning", window->tuningPanel()->kpField()}};
    for (const auto &[name, inside] : docks) {
        QDockWidget *dock = window->dock(QString::fromLatin1(name));
        clickDockTab(*window, name);
        std::printf("DEBUG %s dock %dx%d inside %d,%d %dx%d teleop %d top %d\n", name, dock->width(), dock->height(), rectIn(inside, window.get()).x(), rectIn(inside, window.get()).y(), inside->width(), inside->height(), window->dock(QStringLiteral("teleop"))->height(), window->dock(QStringLiteral("top"))->height());
        EXPECT_TRUE(fullyShown(dock, window.get(), name));
        EXPECT_TRUE(fullyShown(inside, window.get(), name));
    }
}

namespace {
// The share of the window's area the map's squares cover.
double mapShare(const MainWindow &window)
{
    const ronny::widgets::MapView *view = window.mapPanel()->view();
    const QPoint origin = const_cast<MainWindow &>(window).session().models().map().window().origin();
    const int last = ronny::model::MapWindow::kWindowSize - 1;
    const QRectF grid = view->cellRect(origin) | view->cellRect(origin + QPoint(last, last));
    return grid.width() * grid.height() / (window.width() * static_cast<double>(window.height()));
}
} // namespace

TEST_P(WindowAtSize, TheMapIsTheBiggestThingInTheWindow)
{
    const double share = mapShare(*window);
    std::printf("map share at %dx%d: %.1f %%\n", window->width(), window->height(), 100 * share);
    if (GetParam() == QSize(1024, 600)) {
        EXPECT_GE(share, 0.45);
    }
    // No dock is bigger than the map.
    const QSize map = window->mapPanel()->view()->size();
    for (QDockWidget *dock : window->findChildren<QDockWidget *>()) {
        if (dock->isVisible()) {
            EXPECT_LT(dock->width() * dock->height(), map.width() * map.height()) << dock->objectName().toStdString();
        }
    }
}

TEST_P(WindowAtSize, TheRobotDrawingsTextsLieApart)
{
    const ronny::widgets::RobotDrawing &drawing = *window->sensorPanel()->drawing();
    EXPECT_TRUE(textsApart(drawing)) << "before any reading";
    // The longest texts: every side sensor out of range, on two lines.
    window->session().models().robot().setDistances(
        {RONNY_IR_ABOVE_RANGE, RONNY_IR_BELOW_RANGE, RONNY_IR_ABOVE_RANGE, RONNY_IR_BELOW_RANGE, RONNY_IR_ABOVE_RANGE});
    EXPECT_TRUE(textsApart(drawing)) << "out of range";
}

TEST_P(WindowAtSize, ReplayControlsLieInsideTheWindow)
{
    ASSERT_TRUE(openScannedReplay(window->session(), QStringLiteral(RONNY_TEST_SAMPLE_RECORDING)));
    ASSERT_TRUE(waitUntil([this] { return window->replayToolBar()->isVisible(); }));
    spin(50);
    EXPECT_TRUE(fullyShown(window->replayControls()->playButton(), window.get(), "Play"));
    EXPECT_TRUE(fullyShown(window->replayControls()->slider(), window.get(), "the replay slider"));
    EXPECT_TRUE(fullyShown(window->replayControls()->clockLabel(), window.get(), "the replay clock"));
    EXPECT_TRUE(fullyShown(window->teleopPad()->stopButton(), window.get(), "the Stop button"));
    clickDockTab(*window, "sensor-history"); // a tab of its own in one column
    EXPECT_TRUE(fullyShown(window->sensorPlotPanel()->plot(), window.get(), "the plot"));
    EXPECT_TRUE(fullyShown(window->statusBar(), window.get(), "the status bar"));
}

namespace {
// Every shown one-line label is as wide as its text, or elided with the
// whole text in its tooltip.
void expectNoLabelCut(const QWidget &window)
{
    for (const QLabel *label : window.findChildren<QLabel *>()) {
        if (!label->isVisibleTo(&window) || label->text().isEmpty() || label->wordWrap() ||
            label->visibleRegion().isEmpty()) {
            continue;
        }
        if (const auto *elided = qobject_cast<const ronny::widgets::ElidedLabel *>(label)) {
            if (elided->isElided()) {
                EXPECT_TRUE(elided->toolTip().contains(elided->text()))
                    << "elided without the text in its tooltip: " << elided->text().toStdString();
            }
            continue;
        }
        const int needed = label->minimumSizeHint().width();
        EXPECT_GE(label->width(), needed) << "cut: \"" << label->text().toStdString() << "\" is " << label->width()
                                          << " px wide, needs " << needed;
    }
}
} // namespace

TEST_P(WindowAtSize, NoLabelIsCut)
{
    expectNoLabelCut(*window);
    // The map's hover text fits whole, pointing at nothing and at a square;
    // where the footer would cost the map room, the map's tooltip says it.
    const ronny::widgets::ElidedLabel *hover = window->mapPanel()->hoverLabel();
    const bool footer = window->mapPanel()->showsFooter();
    EXPECT_TRUE(!footer || !hover->isElided()) << hover->text().toStdString() << " in " << hover->width() << " px";
    ronny::widgets::MapView *map = window->mapPanel()->view();
    QTest::mouseMove(map, map->cellRect(QPoint(16, 16)).center().toPoint());
    ASSERT_TRUE(waitUntil([&] { return hover->text().startsWith(QStringLiteral("x 16, y 16")); }))
        << hover->text().toStdString();
    if (footer) {
        EXPECT_FALSE(hover->isElided()) << hover->text().toStdString() << " in " << hover->width() << " px";
    } else {
        EXPECT_EQ(map->toolTip(), hover->text());
    }
    // A link's texts in the status bar: the longest it shows.
    ASSERT_TRUE(openScannedReplay(window->session(), QStringLiteral(RONNY_TEST_SAMPLE_RECORDING)));
    ASSERT_TRUE(waitUntil([this] { return window->replayToolBar()->isVisible(); }));
    spin(50);
    expectNoLabelCut(*window);
}

INSTANTIATE_TEST_SUITE_P(LaptopAndDesk, WindowAtSize,
                         ::testing::Values(QSize(1024, 600), QSize(1280, 720), QSize(1920, 1080)),
                         [](const auto &info) {
                             return std::to_string(info.param.width()) + "x" + std::to_string(info.param.height());
                         });

TEST(WindowLayout, AtFullHdTheMapAndThePlotGetTheSpace)
{
    TemporarySettings settings;
    const auto window = shownWindow(settings, QSize(1920, 1080));
    const QSize map = window->mapPanel()->view()->size();
    const QSize plot = window->sensorPlotPanel()->plot()->size();
    EXPECT_GE(map.height(), 1080 * 6 / 10) << map.width() << "x" << map.height();
    // Square map: no wide empty margins beside it.
    EXPECT_LE(map.width() - map.height(), 120) << map.width() << "x" << map.height();
    EXPECT_GE(plot.height(), 300) << plot.width() << "x" << plot.height();
    EXPECT_GE(plot.width(), 500) << plot.width() << "x" << plot.height();
}

TEST(WindowLayout, TheViewMenuHidesAndShowsEveryDockAndResetLayoutRestoresThem)
{
    TemporarySettings settings;
    const auto shown = shownWindow(settings, QSize(1280, 720));
    MainWindow &window = *shown;
    const QStringList docks = {QStringLiteral("teleop"),    QStringLiteral("sensors"),
                               QStringLiteral("tuning"),    QStringLiteral("simulator"),
                               QStringLiteral("sensor-history"), QStringLiteral("inspector"),
                               QStringLiteral("sessions")};
    QMenu *view = nullptr;
    for (QAction *action : window.menuBar()->actions()) {
        if (action->text() == QStringLiteral("&View")) {
            view = action->menu();
        }
    }
    ASSERT_NE(view, nullptr);
    for (const QString &name : docks) {
        QDockWidget *dock = window.dock(name);
        ASSERT_NE(dock, nullptr) << name.toStdString();
        EXPECT_TRUE(view->actions().contains(dock->toggleViewAction())) << name.toStdString();
        dock->toggleViewAction()->trigger();
        EXPECT_TRUE(dock->isHidden()) << name.toStdString();
    }
    // The top panel (the connection bar) is part of the window, always shown.
    EXPECT_FALSE(view->actions().contains(window.dock(QStringLiteral("top"))->toggleViewAction()));
    EXPECT_TRUE(view->actions().contains(window.replayToolBar()->toggleViewAction()));
    window.dock(QStringLiteral("sensors"))->setFloating(true);
    window.resetLayout();
    spin(50);
    for (const QString &name : docks) {
        EXPECT_FALSE(window.dock(name)->isHidden()) << name.toStdString();
        EXPECT_FALSE(window.dock(name)->isFloating()) << name.toStdString();
    }
    EXPECT_TRUE(fullyShown(window.teleopPad()->stopButton(), &window, "the Stop button"));
    EXPECT_FALSE(window.replayToolBar()->isVisible()); // no replay open
}

TEST(WindowLayout, EachScreenSizeKeepsItsOwnLayout)
{
    TemporarySettings settings;
    const QSize screen = QGuiApplication::primaryScreen()->availableGeometry().size();
    {
        MainWindow window(settings.settings());
        window.resize(1100, 650);
        window.show();
        spin(50);
        window.dock(QStringLiteral("sensors"))->hide();
        window.close();
    }
    MainWindow again(settings.settings());
    again.show();
    spin(50);
    EXPECT_TRUE(again.dock(QStringLiteral("sensors"))->isHidden());
    EXPECT_EQ(again.size(), QSize(1100, 650));
    // Another screen size has no saved layout: the default one.
    EXPECT_TRUE(settings.settings().windowState(screen + QSize(320, 200)).isEmpty());
}
