#include "station/dock_arrangement.hpp"

#include <QDockWidget>
#include <QMainWindow>
#include <QTabBar>

namespace ronny::station {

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
