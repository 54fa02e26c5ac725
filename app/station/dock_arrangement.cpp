#include "station/dock_arrangement.hpp"

#include <QDockWidget>
#include <QMainWindow>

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
    (columns == DockColumns::Two ? firstTab : docks.history)->raise();
}

} // namespace ronny::station
