// The station under a real X server with a window manager (openbox on
// Xvfb), at the screen size the test run was started with: the window as
// the program opens it fits the screen with every panel on it, a floated
// dock that went off screen comes back on screen and in front, and
// minimising the window or another window taking the focus stops driving
// (checked on a real pty); with the run's font and palette (a font 1.25
// times the default, light or dark) no label is cut, no dock scrolls
// sideways, every dock tab shows its whole title and the plot's axis texts
// lie apart. Leaves the screen as x11-WxH[-font125-dark].png in the build
// folder.
#include <QDockWidget>
#include <QScreen>
#include <QScrollArea>
#include <QStatusBar>
#include <QTest>
#include <gtest/gtest.h>

#include "station/dock_arrangement.hpp"
#include "station/main_window.hpp"
#include "tests/station/x_server.hpp"
#include "tests/support/event_loop.hpp"
#include "tests/support/pty_pair.hpp"
#include "tests/support/temporary_settings.hpp"
#include "tests/support/window_checks.hpp"

using namespace ronny::link;
using namespace ronny::station;
using namespace ronny::test;

namespace {

constexpr int kWindowManagerMs = 15000; // a loaded machine may be slow to map and focus

class RealWindow : public ::testing::Test {
protected:
    void SetUp() override
    {
        if (!xSkipReason().isEmpty()) {
            GTEST_SKIP() << xSkipReason().toStdString();
        }
        robot = std::make_unique<PtyPair>();
        window = std::make_unique<MainWindow>(settings.settings());
        window->showForScreen();
        ASSERT_TRUE(waitUntil(
            [this] {
                window->activateWindow();
                return window->isActiveWindow();
            },
            kWindowManagerMs))
            << "the window manager never gave the window the focus";
        window->session().openSerial(robot->slavePath(), 115200);
        ASSERT_TRUE(waitUntil([this] { return window->session().link()->state() == LinkState::Open; }));
        spin(200); // the window manager's last configure events
    }
    void TearDown() override
    {
        window.reset();
        robot.reset();
    }
    QByteArray sentWithin(int ms)
    {
        QByteArray all;
        for (const TimedBytes &chunk : robot->collect(ms)) {
            all += chunk.bytes;
        }
        return all;
    }
    void startDriving()
    {
        window->mapPanel()->view()->setFocus();
        ASSERT_TRUE(waitUntil([this] { return window->teleop().isArmed(); }));
        QTest::keyPress(window->mapPanel()->view(), Qt::Key_W);
        ASSERT_TRUE(sentWithin(200).contains(static_cast<char>(RONNY_HDR_DRIVE_FORWARD)));
    }
    TemporarySettings settings;
    std::unique_ptr<PtyPair> robot;
    std::unique_ptr<MainWindow> window;
};

} // namespace

TEST_F(RealWindow, TheWindowFitsTheScreenWithEveryPanelOnIt)
{
    // Scaled screens round device pixels to logical ones: one pixel of slack.
    const int slack = window->devicePixelRatio() == 1.0 ? 0 : 1;
    const QRect screen = window->screen()->availableGeometry().adjusted(-slack, -slack, slack, slack);
    const QRect frame = window->frameGeometry();
    const QString render = QStringLiteral(RONNY_TEST_OUTPUT_DIR "/x11-%1.png").arg(xLookName());
    EXPECT_TRUE(window->screen()->grabWindow(0).save(render)) << render.toStdString();
    EXPECT_TRUE(screen.contains(frame)) << "frame " << frame.x() << "," << frame.y() << " " << frame.width() << "x"
                                        << frame.height() << " on a screen of " << screen.width() << "x"
                                        << screen.height();
    EXPECT_TRUE(fullyShown(window->teleopPad()->stopButton(), window.get(), "the Stop button"));
    EXPECT_TRUE(fullyShown(window->dock(QStringLiteral("sensors")), window.get(), "the sensors"));
    // Panels that share a column are tabs: each is shown whole once its
    // tab is chosen and, on a small screen, its panel scrolled to it (at
    // 1024 x 600 the sensor history scrolls down to its plot).
    const auto shownOnItsTab = [this](const char *dock, QWidget *widget, const char *what) {
        window->dock(QString::fromLatin1(dock))->raise();
        spin(100);
        for (QWidget *parent = widget->parentWidget(); parent; parent = parent->parentWidget()) {
            if (auto *area = qobject_cast<QScrollArea *>(parent)) {
                area->ensureWidgetVisible(widget, 0, 0);
                break;
            }
        }
        spin(100);
        return fullyShown(widget, window.get(), what);
    };
    EXPECT_TRUE(shownOnItsTab("tuning", window->tuningPanel()->kpField(), "the KP field"));
    EXPECT_TRUE(shownOnItsTab("sensor-history", window->sensorPlotPanel()->plot(), "the plot"));
    EXPECT_TRUE(fullyShown(window->statusBar(), window.get(), "the status bar"));
    EXPECT_TRUE(fullyShown(window->mapPanel()->view(), window.get(), "the map"));
}

// With the window's real fonts (and a larger one, a dark palette: the
// run's options), raised in turn: no label cut, no dock scrolling sideways,
// every dock tab titled whole, the plot's axis texts apart.
TEST_F(RealWindow, EveryTextIsWholeAndNothingScrollsSideways)
{
    for (const char *name : {"teleop", "sensors", "sensor-history", "events", "tuning", "simulator", "inspector",
                             "sessions"}) {
        showDockTab(*window, window->dock(QString::fromLatin1(name)));
        spin(100);
        const QStringList sideways = sidewaysScrolling(*window);
        EXPECT_TRUE(sideways.isEmpty()) << name << " raised: " << sideways.join(QStringLiteral("; ")).toStdString();
        EXPECT_TRUE(noLabelCut(*window)) << name << " raised";
    }
    EXPECT_TRUE(dockTabsWhole(*window));
    showDockTab(*window, window->dock(QStringLiteral("sensor-history")));
    spin(100);
    EXPECT_TRUE(axisLabelsApart(*window->sensorPlotPanel()->plot()));
    EXPECT_TRUE(textsApart(*window->sensorPanel()->drawing()));
}

TEST_F(RealWindow, AFloatedDockComesBackOnScreenAndInFront)
{
    QDockWidget *sensors = window->dock(QStringLiteral("sensors"));
    sensors->setFloating(true);
    ASSERT_TRUE(waitUntil([sensors] { return sensors->isFloating() && sensors->isVisible(); }, kWindowManagerMs));
    spin(200);
    // Left far off the screen (a layout from a bigger screen), closed and
    // shown again from the View menu.
    const QRect screen = window->screen()->availableGeometry();
    sensors->move(screen.right() + 600, screen.bottom() + 600);
    spin(200);
    sensors->toggleViewAction()->trigger();
    spin(100);
    sensors->toggleViewAction()->trigger();
    ASSERT_TRUE(waitUntil([&] { return screen.contains(sensors->frameGeometry()); }, kWindowManagerMs))
        << "at " << sensors->frameGeometry().x() << "," << sensors->frameGeometry().y();
    // In front: the screen shows the dock's own pixels where it lies.
    const QRect inside(sensors->mapToGlobal(QPoint(sensors->width() / 4, sensors->height() / 4)),
                       QSize(sensors->width() / 2, sensors->height() / 2));
    EXPECT_TRUE(waitUntil(
        [&] {
            const QImage onScreen = window->screen()->grabWindow(0, inside.x(), inside.y(), inside.width(),
                                                                 inside.height()).toImage();
            const QImage own = sensors->grab(QRect(sensors->mapFromGlobal(inside.topLeft()), inside.size())).toImage();
            return onScreen.convertToFormat(QImage::Format_RGB32) == own.convertToFormat(QImage::Format_RGB32);
        },
        kWindowManagerMs))
        << "the floated dock is behind another window";
}

TEST_F(RealWindow, MinimisingStopsDrivingAtOnce)
{
    startDriving();
    window->showMinimized();
    ASSERT_TRUE(waitUntil([this] { return window->isMinimized(); }, kWindowManagerMs));
    const QByteArray after = sentWithin(300);
    QTest::keyRelease(window->mapPanel()->view(), Qt::Key_W);
    EXPECT_TRUE(after.endsWith(static_cast<char>(RONNY_HDR_STOP))) << after.toHex().toStdString();
    EXPECT_TRUE(sentWithin(300).isEmpty());
}

TEST_F(RealWindow, AnotherWindowTakingTheFocusStopsDriving)
{
    startDriving();
    QWidget other;
    other.setWindowTitle(QStringLiteral("another program"));
    other.resize(300, 200);
    other.show();
    ASSERT_TRUE(waitUntil(
        [&other] {
            other.activateWindow();
            return other.isActiveWindow();
        },
        kWindowManagerMs));
    const QByteArray after = sentWithin(300);
    QTest::keyRelease(window->mapPanel()->view(), Qt::Key_W);
    EXPECT_TRUE(after.endsWith(static_cast<char>(RONNY_HDR_STOP))) << after.toHex().toStdString();
    EXPECT_TRUE(sentWithin(300).isEmpty());
}
