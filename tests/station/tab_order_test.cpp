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
