#include "station/dock_arrangement.hpp"

#include <QChildEvent>
#include <QDockWidget>
#include <QMainWindow>
#include <QPointer>
#include <QTabBar>
#include <QTimer>

namespace ronny::station {

namespace {
// Qt's dock tab bars elide their titles where the tabs do not fit ("Sen…"
// for both Sensors and Sensor history); whole titles, with scroll arrows
// at the bar's end instead, say which tab is which.
void showWholeDockTabTitles(const QMainWindow &window)
{
    for (QTabBar *bar : window.findChildren<QTabBar *>(Qt::FindDirectChildrenOnly)) {
        bar->setElideMode(Qt::ElideNone);
        bar->setUsesScrollButtons(true);
    }
}

// The main window makes a tab bar when docks are first tabbed together
// (also by a drag or a restored layout) and sets it up after making it:
// the titles are made whole once that is done.
class WholeDockTabTitles : public QObject {
public:
    static constexpr const char *kName = "whole-dock-tab-titles";
    explicit WholeDockTabTitles(QMainWindow &window) : QObject(&window), window_(&window)
    {
        setObjectName(QLatin1String(kName));
        window.installEventFilter(this);
    }
    bool eventFilter(QObject *, QEvent *event) override
    {
        if (event->type() == QEvent::ChildAdded && static_cast<QChildEvent *>(event)->child()->isWidgetType()) {
            QTimer::singleShot(0, this, [this] { showWholeDockTabTitles(*window_); });
        }
        return false;
    }

private:
    QPointer<QMainWindow> window_;
};
} // namespace

DockColumns dockColumnsFor(QSize window)
{
    return window.width() >= kTwoColumnsFromWidth ? DockColumns::Two : DockColumns::One;
}

void arrangeDocks(QMainWindow &window, const StationDocks &docks, DockColumns columns)
{
    QList<QDockWidget *> all = {docks.top, docks.teleop, docks.sensors, docks.history};
    all << docks.tabs;
    // Out of every split and tab group first: each is placed afresh.
    for (QDockWidget *dock : all) {
        dock->setFloating(false);
        window.removeDockWidget(dock);
    }
    window.addDockWidget(Qt::RightDockWidgetArea, docks.top);
    window.splitDockWidget(docks.top, docks.teleop, Qt::Vertical);
    QDockWidget *firstTab = docks.tabs.value(0);
    if (columns == DockColumns::Two) {
        window.splitDockWidget(docks.teleop, docks.history, Qt::Horizontal);
        window.splitDockWidget(docks.teleop, docks.sensors, Qt::Vertical);
        window.splitDockWidget(docks.history, firstTab, Qt::Vertical);
        for (qsizetype i = 1; i < docks.tabs.size(); ++i) {
            window.tabifyDockWidget(docks.tabs[i - 1], docks.tabs[i]);
        }
    } else {
        window.splitDockWidget(docks.teleop, docks.sensors, Qt::Vertical);
        window.tabifyDockWidget(docks.sensors, docks.history);
        QDockWidget *previous = docks.history;
        for (QDockWidget *tab : docks.tabs) {
            window.tabifyDockWidget(previous, tab);
            previous = tab;
        }
    }
    for (QDockWidget *dock : all) {
        dock->show();
    }
    showDockTab(window, columns == DockColumns::Two ? firstTab : docks.history);
    if (!window.findChild<QObject *>(QLatin1String(WholeDockTabTitles::kName), Qt::FindDirectChildrenOnly)) {
        new WholeDockTabTitles(window);
    }
    showWholeDockTabTitles(window);
}

// The main window's tab bars carry each tab's dock as its data.
QTabBar *dockTabBar(const QMainWindow &window, const QDockWidget *dock, int *index)
{
    const auto id = reinterpret_cast<quintptr>(dock);
    for (QTabBar *bar : window.findChildren<QTabBar *>(Qt::FindDirectChildrenOnly)) {
        for (int tab = 0; tab < bar->count(); ++tab) {
            if (bar->tabData(tab).value<quintptr>() == id) {
                *index = tab;
                return bar;
            }
        }
    }
    *index = -1;
    return nullptr;
}

void showDockTab(QMainWindow &window, QDockWidget *dock)
{
    dock->raise();
    int index = -1;
    if (QTabBar *bar = dockTabBar(window, dock, &index)) {
        bar->setCurrentIndex(index);
    }
}

} // namespace ronny::station
