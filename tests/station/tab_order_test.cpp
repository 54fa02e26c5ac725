// Tab from the keyboard: starting at the connection bar, Tab visits every
// control the window shows exactly once, in the order the eye reads the
// panels (connection bar, map, driving column, history column, replay), never
// sticks in a table, and comes back to where it started.
#include <QAbstractItemView>
#include <QApplication>
#include <QTest>
#include <gtest/gtest.h>

#include "link/replay_link.hpp"
#include "station/main_window.hpp"
#include "tests/support/event_loop.hpp"
#include "tests/support/scanned_replay.hpp"
#include "tests/support/temporary_settings.hpp"
#include "widgets/focus_ring.hpp"

using namespace ronny::station;
using namespace ronny::test;

namespace {

QString describe(const QWidget *widget)
{
    QStringList path;
    for (const QWidget *up = widget; up && !up->isWindow(); up = up->parentWidget()) {
        path << QLatin1String(up->metaObject()->className()) + (up->objectName().isEmpty() ? QString() : QLatin1Char('#') + up->objectName());
    }
    return path.join(QStringLiteral(" < "));
}

// Controls a user can reach with Tab now: shown, enabled, taking Tab focus.
QSet<QWidget *> reachable(QWidget *window)
{
    QSet<QWidget *> widgets;
    for (QWidget *widget : window->findChildren<QWidget *>()) {
        if ((widget->focusPolicy() & Qt::TabFocus) == Qt::TabFocus && widget->isVisible() && widget->isEnabled() &&
            !widget->focusProxy()) {
            widgets.insert(widget);
        }
    }
    return widgets;
}

// Tab from the focus until it returns, at most `limit` times.
QList<QWidget *> walk(Qt::KeyboardModifiers modifiers, int limit)
{
    QList<QWidget *> visited;
    QWidget *start = QApplication::focusWidget();
    for (int i = 0; i < limit; ++i) {
        // Shift+Tab arrives as Backtab, as from a real keyboard.
        QTest::keyClick(QApplication::focusWidget(), modifiers & Qt::ShiftModifier ? Qt::Key_Backtab : Qt::Key_Tab,
                        modifiers);
        QWidget *now = QApplication::focusWidget();
        if (!now || now == start) {
            break;
        }
        visited << now;
    }
    visited.prepend(start);
    return visited;
}

class TabOrder : public ::testing::Test {
protected:
    void SetUp() override
    {
        window = std::make_unique<MainWindow>(settings.settings());
        window->resize(1280, 720);
        window->show();
        window->activateWindow();
        // A replay at its end: the inspector has rows (a table with rows
        // is where Tab used to stick) and the replay toolbar is shown.
        ASSERT_TRUE(openScannedReplay(window->session(), QStringLiteral(RONNY_TEST_SAMPLE_RECORDING)));
        window->session().replay()->jumpToEnd();
        window->session().replay()->finishSeek();
        ASSERT_TRUE(waitUntil([this] { return window->session().models().log().rowCount() > 3; }));
        window->dock(QStringLiteral("inspector"))->raise();
        spin(150); // laid out, the tab order built
        window->connectionBar()->portBox()->setFocus(Qt::TabFocusReason);
        ASSERT_TRUE(waitUntil([this] { return window->connectionBar()->portBox()->hasFocus(); }));
    }
    TemporarySettings settings;
    std::unique_ptr<MainWindow> window;
};

} // namespace

TEST_F(TabOrder, VisitsEveryControlOnceAndReturns)
{
    const QSet<QWidget *> expected = reachable(window.get());
    const QList<QWidget *> visited = walk(Qt::NoModifier, 3 * static_cast<int>(expected.size()) + 10);
    ASSERT_EQ(QApplication::focusWidget(), window->connectionBar()->portBox()) << "Tab did not come back";
    const QSet<QWidget *> seen(visited.begin(), visited.end());
    EXPECT_EQ(seen.size(), visited.size()) << "a control was visited twice";
    for (QWidget *widget : expected) {
        EXPECT_TRUE(seen.contains(widget)) << "never reached: " << describe(widget).toStdString();
    }
    for (QWidget *widget : visited) {
        EXPECT_TRUE(expected.contains(widget)) << "reached a hidden or disabled control: "
                                               << describe(widget).toStdString();
    }
    // The tables are one stop each: Tab leaves them.
    EXPECT_EQ(visited.count(window->protocolInspector()->table()) +
                  visited.count(window->sessionList()->table()),
              static_cast<int>(seen.contains(window->protocolInspector()->table())) +
                  static_cast<int>(seen.contains(window->sessionList()->table())));
}

namespace {
// The ring's colour at the middle of each side of `ring` that lies inside
// the window's picture, `inset` pixels into the ring.
int ringSidesIn(const QImage &window, const QRect &ring, const QColor &colour)
{
    const int inset = ronny::widgets::FocusRing::kWidth / 2;
    const QPoint sides[] = {{ring.center().x(), ring.top() + inset},
                            {ring.center().x(), ring.bottom() - inset},
                            {ring.left() + inset, ring.center().y()},
                            {ring.right() - inset, ring.center().y()}};
    int found = 0;
    for (const QPoint &point : sides) {
        found += window.rect().contains(point) && window.pixelColor(point) == colour;
    }
    return found;
}
} // namespace

TEST_F(TabOrder, EveryTabStopShowsItsFocus)
{
    auto *ring = window->findChild<ronny::widgets::FocusRing *>();
    ASSERT_NE(ring, nullptr);
    const QColor highlight = window->palette().color(QPalette::Highlight);
    QWidget *start = QApplication::focusWidget();
    int stops = 0;
    for (QWidget *widget = start; stops == 0 || (widget && widget != start); widget = QApplication::focusWidget()) {
        ++stops;
        ASSERT_LT(stops, 200) << "Tab did not come back";
        EXPECT_EQ(ring->target(), widget) << describe(widget).toStdString();
        ASSERT_TRUE(ring->isVisible()) << describe(widget).toStdString() << " visible " << widget->isVisible()
                                       << " region " << widget->visibleRegion().boundingRect().width() << "x"
                                       << widget->visibleRegion().boundingRect().height() << " at "
                                       << widget->mapTo(window.get(), QPoint()).y() << " size " << widget->height();
        // Around the part of the widget that is seen, drawn over everything.
        const QRect around = ring->geometry();
        const QRect seen = widget->visibleRegion().boundingRect();
        const QRect seenInWindow(widget->mapTo(window.get(), seen.topLeft()), seen.size());
        EXPECT_TRUE(around.contains(seenInWindow)) << describe(widget).toStdString();
        const QImage picture = window->grab().toImage();
        EXPECT_GE(ringSidesIn(picture, around, highlight), 3) << describe(widget).toStdString();
        QTest::keyClick(widget, Qt::Key_Tab);
    }
    EXPECT_GE(stops, 20);
    // No focus in the window, no ring.
    QApplication::focusWidget()->clearFocus();
    spin(0);
    EXPECT_FALSE(ring->isVisible());
}

TEST_F(TabOrder, FollowsTheVisualOrderOfThePanels)
{
    // A replay's controls sit in the top panel under the connection bar.
    const QList<QWidget *> panels = {window->connectionBar(), window->replayControls(), window->mapPanel(),
                                     window->teleopPad(), window->sensorPlotPanel(), window->eventList(),
                                     window->protocolInspector()};
    const auto panelOf = [&panels](QWidget *widget) {
        for (qsizetype i = 0; i < panels.size(); ++i) {
            if (panels[i] == widget || panels[i]->isAncestorOf(widget)) {
                return static_cast<int>(i);
            }
        }
        return -1;
    };
    int last = 0;
    QStringList order;
    for (QWidget *widget : walk(Qt::NoModifier, 200)) {
        const int panel = panelOf(widget);
        order << describe(widget);
        if (panel >= 0) {
            EXPECT_GE(panel, last) << describe(widget).toStdString() << " after panel " << last << ":\n"
                                   << order.join(QLatin1Char('\n')).toStdString();
            last = std::max(last, panel);
        }
    }
    EXPECT_EQ(last, static_cast<int>(panels.size()) - 1);
    EXPECT_TRUE(order.contains(describe(window->protocolInspector()->table())));
    // Inside the plot panel, left to right: Pause before the series'
    // toggles, CSV/PNG in the first row before them too.
    const QList<QWidget *> visited = walk(Qt::NoModifier, 200);
    const auto at = [&visited](QWidget *widget) { return visited.indexOf(widget); };
    EXPECT_LT(at(window->sensorPlotPanel()->seriesToggle(0)), at(window->sensorPlotPanel()->seriesToggle(1)));
    EXPECT_LT(at(window->connectionBar()->closeButton()), at(window->mapPanel()->view()));
    // A replay's controls are in the top panel, under the connection bar.
    EXPECT_LT(at(window->replayControls()->playButton()), at(window->mapPanel()->view()));
}
