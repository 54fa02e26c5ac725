// The window on laptop and desk screens (offscreen platform): at 1024x600,
// 1280x720 and 1920x1080 the teleop pad with its Stop, the sensors, tuning,
// the plot, the status bar and, during a replay, the replay controls lie
// fully inside the window; the window may be made that small; at 1920x1080
// the map and the plot get the space; no label is cut (a text that does not
// fit is elided on purpose, with all of it in the tooltip; the map's hover
// text fits whole; the robot drawing's texts lie apart). Each size leaves a
// screenshot in the tests' output folder of the build tree (layout-WxH.png).
// The Swedish window (longer words) is checked the same way at 1024x600 and
// 1280x720 (layout-sv_WxH.png).
#include <QDir>
#include <QDockWidget>
#include <QFile>
#include <QHeaderView>
#include <QScrollArea>
#include <QScrollBar>
#include <QAbstractScrollArea>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QGuiApplication>
#include <QLabel>
#include <QMenuBar>
#include <QScreen>
#include <QStatusBar>
#include <QTabBar>
#include <QTest>
#include <gtest/gtest.h>

#include "station/appearance.hpp"
#include "station/dock_arrangement.hpp"
#include "station/main_window.hpp"
#include "station/station_language.hpp"
#include "tests/support/event_loop.hpp"
#include "tests/support/scanned_replay.hpp"
#include "tests/support/sensor_samples.hpp"
#include "tests/support/session_files.hpp"
#include "tests/support/temporary_settings.hpp"
#include "tests/support/window_checks.hpp"
#include "widgets/elided_label.hpp"
#include "widgets/session_list.hpp"
#include "widgets/session_note.hpp"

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

// A screen size and the application's font and palette (the default, or
// a font 1.25 times the default in the light and the dark palette), in
// English or Swedish.
struct Look {
    QSize size;
    Appearance appearance;
    bool swedish = false;
};

// "1280x720", "1280x720_font125_dark", "sv_1024x600".
std::string lookName(const Look &look)
{
    std::string name = std::string(look.swedish ? "sv_" : "") + std::to_string(look.size.width()) + "x" +
                       std::to_string(look.size.height());
    if (look.appearance.fontScale != 1.0) {
        name += "_font" + std::to_string(static_cast<int>(look.appearance.fontScale * 100));
    }
    if (look.appearance.palette != PaletteChoice::Desktop) {
        name += look.appearance.palette == PaletteChoice::Dark ? "_dark" : "_light";
    }
    return name;
}

class WindowAtSize : public ::testing::TestWithParam<Look> {
protected:
    void SetUp() override
    {
        applyAppearance(GetParam().appearance);
        if (GetParam().swedish) {
            language = useLanguage(localeOf(LanguageChoice::Swedish));
            ASSERT_FALSE(language.note.has_value()) << language.note->toStdString();
        }
        window = shownWindow(settings, GetParam().size);
    }
    void TearDown() override
    {
        const QString name =
            QStringLiteral(RONNY_TEST_OUTPUT_DIR "/layout-%1.png").arg(QString::fromStdString(lookName(GetParam())));
        EXPECT_TRUE(window->grab().save(name)) << name.toStdString();
        window.reset();
        applyAppearance({});
        language = {};
        QLocale::setDefault(localeOf(LanguageChoice::English));
    }
    QSize screenSize() const { return GetParam().size; }
    StationLanguage language;
    TemporarySettings settings;
    std::unique_ptr<MainWindow> window;
};

// How far the scroll area around `inside` scrolls down (0: not at all).
int verticalScrollRange(const QWidget *inside)
{
    for (const QWidget *up = inside->parentWidget(); up; up = up->parentWidget()) {
        if (const auto *area = qobject_cast<const QAbstractScrollArea *>(up)) {
            return area->verticalScrollBar()->maximum();
        }
    }
    return 0;
}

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
        EXPECT_TRUE(fullyShown(dock, window.get(), name));
        EXPECT_TRUE(fullyShown(inside, window.get(), name));
        // The drawing and the plot scale to what their docks get: the
        // panels around them never scroll (the Sensors panel did at
        // 1024 x 600 with a fixed minimum drawing).
        if (inside != window->tuningPanel()->kpField()) {
            EXPECT_EQ(verticalScrollRange(inside), 0) << name << " scrolls vertically";
        }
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
    if (screenSize() == QSize(1024, 600)) {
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

// The sensors' values are whole at their longest: a long mission's
// distances (six digits of millimetres), every tape found, the bus
// counters in the thousands.
TEST_P(WindowAtSize, TheSensorValuesAreWhole)
{
    ronny::model::RobotState &robot = window->session().models().robot();
    robot.setMode(ronny::model::RobotMode::Autonomous);
    robot.addOdometry(-123456, 0);
    robot.addOdometry(150000, 0);
    for (int tape = 0; tape < 12; ++tape) {
        robot.noteTapeFound();
    }
    robot.setTapeReference(1023);
    robot.setBusHealth({65535, 65535, 65535, 65535});
    robot.setDistances({1340, 80, 1340, 80, 1340});
    clickDockTab(*window, "sensors");
    spin(50);
    EXPECT_TRUE(noLabelCut(*window)) << "the top of the panel";
    EXPECT_TRUE(textsApart(*window->sensorPanel()->drawing()));
    // Where the panel scrolls (a small screen), its foot too.
    for (QWidget *up = window->sensorPanel()->parentWidget(); up; up = up->parentWidget()) {
        if (auto *area = qobject_cast<QScrollArea *>(up)) {
            area->verticalScrollBar()->setValue(area->verticalScrollBar()->maximum());
            break;
        }
    }
    spin(20);
    EXPECT_TRUE(noLabelCut(*window)) << "the foot of the panel";
}

// The plot's tick labels, its units and "paused" lie apart and inside it,
// following the live data and paused on a long view (minutes on the time
// axis, metres of distance driven).
TEST_P(WindowAtSize, ThePlotsAxisLabelsLieApart)
{
    ronny::model::SensorHistory &history = window->session().models().history();
    for (int tenth = 0; tenth <= 6000; ++tenth) {
        addRelay(history, tenth / 10.0, 1340, 80, 1340, 80, 1340);
        addOdometry(history, tenth / 10.0 + 0.05, 25); // 150 m in ten minutes
    }
    clickDockTab(*window, "sensor-history");
    ronny::widgets::SensorPlot *plot = window->sensorPlotPanel()->plot();
    ASSERT_TRUE(fullyShown(plot, window.get(), "the plot"));
    EXPECT_TRUE(axisLabelsApart(*plot)) << "live, the last seconds";
    plot->setFrozenRange({0, 600});
    EXPECT_TRUE(axisLabelsApart(*plot)) << "paused, ten minutes";
    plot->setFrozenRange({100, 101.5});
    EXPECT_TRUE(axisLabelsApart(*plot)) << "paused, a second and a half";
    const QString name = QStringLiteral(RONNY_TEST_OUTPUT_DIR "/layout-plot-%1.png")
                             .arg(QString::fromStdString(lookName(GetParam())));
    EXPECT_TRUE(plot->grab().save(name)) << name.toStdString();
}

// Each dock's tab shows its whole title.
TEST_P(WindowAtSize, TheDockTabsShowTheirTitles) { EXPECT_TRUE(dockTabsWhole(*window)); }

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
    EXPECT_EQ(verticalScrollRange(window->sensorPlotPanel()->plot()), 0) << "the plot's panel scrolls";
    EXPECT_TRUE(fullyShown(window->statusBar(), window.get(), "the status bar"));
}


// Nothing scrolls sideways, on a laptop's screen or a desk's: each dock,
// raised in its tab group, fits its width (the Sensors dock scrolled at
// 1024 x 600 before).
TEST_P(WindowAtSize, NoPanelScrollsSideways)
{
    for (const char *name : {"teleop", "sensors", "sensor-history", "events", "tuning", "simulator", "inspector",
                             "sessions"}) {
        clickDockTab(*window, name);
        const QStringList found = sidewaysScrolling(*window);
        EXPECT_TRUE(found.isEmpty()) << name << " raised: " << found.join(QStringLiteral("; ")).toStdString();
    }
}

// The pad is a strip while the robot drives itself (the simulated robot's
// switch to autonomous, which the control unit reports), and whole in
// manual mode; the docks under it take and give the room.
TEST_P(WindowAtSize, TheTeleopPadCollapsesInAutonomousMode)
{
    QDockWidget *teleop = window->dock(QStringLiteral("teleop"));
    EXPECT_TRUE(window->teleopPad()->isCompact()) << "no robot to drive";
    ASSERT_TRUE(window->session().openSimulation(QStringLiteral(RONNY_TEST_MAZE_DIR "/01-straight.txt")));
    const ronny::model::RobotState &robot = window->session().models().robot();
    window->simControls()->modeSwitch()->setCurrentIndex(1); // manual
    ASSERT_TRUE(waitUntil([&] { return robot.mode() == ronny::model::RobotMode::Manual; }, 5000));
    ASSERT_TRUE(waitUntil([&] { return !window->teleopPad()->isCompact(); }));
    spin(50);
    const int whole = teleop->height();
    EXPECT_TRUE(fullyShown(window->teleopPad()->button(ronny::session::DriveCommand::Forward), window.get(),
                           "Forward"));
    window->simControls()->modeSwitch()->setCurrentIndex(0); // autonomous
    ASSERT_TRUE(waitUntil([&] { return robot.mode() == ronny::model::RobotMode::Autonomous; }, 5000));
    ASSERT_TRUE(waitUntil([&] { return window->teleopPad()->isCompact(); }));
    ASSERT_TRUE(waitUntil([&] { return teleop->height() < whole * 2 / 3; }))
        << "strip " << teleop->height() << " px, whole " << whole << " px";
    EXPECT_TRUE(fullyShown(window->teleopPad()->stopButton(), window.get(), "Stop in the strip"));
    std::printf("teleop dock at %s: %d px whole, %d px as a strip\n", lookName(GetParam()).c_str(),
                whole, teleop->height());
    window->simControls()->modeSwitch()->setCurrentIndex(1);
    ASSERT_TRUE(waitUntil([&] { return !window->teleopPad()->isCompact(); }, 5000));
    ASSERT_TRUE(waitUntil([&] { return teleop->height() >= whole * 9 / 10; })) << teleop->height() << " of " << whole;
    EXPECT_TRUE(fullyShown(window->teleopPad()->button(ronny::session::DriveCommand::Forward), window.get(),
                           "Forward"));
}


TEST_P(WindowAtSize, NoLabelIsCut)
{
    EXPECT_TRUE(noLabelCut(*window));
    // The status bar's fields are whole, with a link open too (at 1024 x
    // 600 with a larger font they were elided).
    const auto statusWhole = [this](const char *when) {
        for (const ronny::widgets::ElidedLabel *field : window->linkStatusBar()->labels()) {
            EXPECT_FALSE(field->isElided()) << when << ": " << field->text().toStdString();
        }
    };
    statusWhole("no link");
    // The map's hover text fits whole, pointing at nothing and at a square;
    // where the footer would cost the map room, the map's tooltip says it.
    const ronny::widgets::ElidedLabel *hover = window->mapPanel()->hoverLabel();
    const bool footer = window->mapPanel()->showsFooter();
    EXPECT_TRUE(!footer || !hover->isElided()) << hover->text().toStdString() << " in " << hover->width() << " px";
    ronny::widgets::MapView *map = window->mapPanel()->view();
    // From another square first: the last test may have left the pointer
    // on this one, and a move to where it is moves nothing.
    QTest::mouseMove(map, map->cellRect(QPoint(15, 15)).center().toPoint());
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
    EXPECT_TRUE(noLabelCut(*window));
    statusWhole("a replay open");
}

// Every column of the session list is in view: a text too long for its
// column is elided, and its cell's tooltip holds all of it.
TEST_P(WindowAtSize, TheSessionListsColumnsFitOrElideWithTheirTextInTheTooltip)
{
    QTemporaryDir folder;
    ASSERT_TRUE(writeSessionFile(QDir(folder.path()).filePath(QStringLiteral("2026-06-01_10-00-00.ronnyrec")), "serial",
                                 {"port", "/dev/serial/by-id/usb-FTDI_FT232R_USB_UART_A50285BI-if00-port0"}, 95000000));
    QFile damaged(QDir(folder.path()).filePath(QStringLiteral("2026-06-02_10-00-00.ronnyrec")));
    ASSERT_TRUE(damaged.open(QIODevice::WriteOnly));
    damaged.write("not a recording, but in the folder all the same");
    damaged.close();
    ASSERT_TRUE(ronny::widgets::writeNote(QDir(folder.path()).filePath(QStringLiteral("2026-06-01_10-00-00.ronnyrec")),
                                          QStringLiteral("KP 6400 and KD 5120: held the line on the long corridor but "
                                                         "swung twice at the dead end\nsecond line")).isEmpty());
    ronny::widgets::SessionList *list = window->sessionList();
    QSignalSpy refreshed(list, &ronny::widgets::SessionList::refreshed);
    window->session().setRecordingDirectory(folder.path());
    ASSERT_TRUE(waitUntil([&] { return !refreshed.isEmpty(); }));
    window->dock(QStringLiteral("sessions"))->raise();
    spin(100);
    QTableView *table = list->table();
    ASSERT_TRUE(fullyShown(table, window.get(), "the session list"));
    const int visible = table->viewport()->width();
    const QFontMetrics metrics = table->fontMetrics();
    for (int column = 0; column < ronny::widgets::SessionTableModel::ColumnCount; ++column) {
        const int right = table->horizontalHeader()->sectionViewportPosition(column) +
                          table->horizontalHeader()->sectionSize(column);
        EXPECT_LE(right, visible) << "column " << column << " ends beyond the list's edge";
        EXPECT_GE(table->horizontalHeader()->sectionSize(column), metrics.averageCharWidth() * 4) << column;
        for (int row = 0; row < list->model()->rowCount(); ++row) {
            const QModelIndex cell = list->model()->index(row, column);
            const QString text = cell.data().toString();
            if (metrics.horizontalAdvance(text) > table->horizontalHeader()->sectionSize(column) - 8) {
                EXPECT_TRUE(cell.data(Qt::ToolTipRole).toString().contains(text.left(text.size() - 2)))
                    << "elided without its text in the tooltip: " << text.toStdString();
            }
        }
    }
    EXPECT_TRUE(window->grab().save(QStringLiteral(RONNY_TEST_OUTPUT_DIR "/layout-sessions-%1.png")
                                        .arg(QString::fromStdString(lookName(GetParam())))));
}

constexpr Appearance kLargerLight{1.25, PaletteChoice::Light};
constexpr Appearance kLargerDark{1.25, PaletteChoice::Dark};
INSTANTIATE_TEST_SUITE_P(LaptopAndDesk, WindowAtSize,
                         ::testing::Values(Look{{1024, 600}, {}}, Look{{1280, 720}, {}}, Look{{1920, 1080}, {}},
                                           Look{{1024, 600}, kLargerLight}, Look{{1024, 600}, kLargerDark},
                                           Look{{1280, 720}, kLargerLight}, Look{{1280, 720}, kLargerDark}),
                         [](const auto &info) { return lookName(info.param); });
// The Swedish window on the laptop screens (station_language.hpp).
INSTANTIATE_TEST_SUITE_P(Swedish, WindowAtSize,
                         ::testing::Values(Look{{1024, 600}, {}, true}, Look{{1280, 720}, {}, true}),
                         [](const auto &info) { return lookName(info.param); });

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
