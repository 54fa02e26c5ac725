// Where the window's docks stand by default, right of the map, which takes
// the window's whole height between the menu and the status bar (the map is
// the biggest thing in the window at every size):
//
// - the top panel (the robot's connection, the mission strip, a replay's
//   controls) spans the right area, always shown, without a title bar;
// - under it, from 1440 px of window width, two columns: driving (Manual
//   driving over Sensors) and history (Sensor history over the tabs);
// - below that width one column: Manual driving over one group of tabs
//   (Sensors, Sensor history and the rest), so that at 1024 x 600 the map
//   keeps its full height and about half the window.
#ifndef RONNY_STATION_DOCK_ARRANGEMENT_HPP
#define RONNY_STATION_DOCK_ARRANGEMENT_HPP

#include <QList>
#include <QSize>

class QDockWidget;
class QMainWindow;
class QTabBar;

namespace ronny::station {

enum class DockColumns { One, Two };

// Two columns from this window width on.
constexpr int kTwoColumnsFromWidth = 1440;
DockColumns dockColumnsFor(QSize window);

struct StationDocks {
    QDockWidget *top = nullptr;
    QDockWidget *teleop = nullptr;
    QDockWidget *sensors = nullptr;
    QDockWidget *history = nullptr;
    // Tabbed under the history (two columns) or with everything (one), in
    // this order; the first is raised.
    QList<QDockWidget *> tabs;
};

// Puts every dock in its default place (docked, shown) for `columns`.
void arrangeDocks(QMainWindow &window, const StationDocks &docks, DockColumns columns);

// Makes `dock` the current tab of its group (QDockWidget::raise() does so
// only when the dock is the main window's last child).
void showDockTab(QMainWindow &window, QDockWidget *dock);
// The tab bar of the group `dock` is in, and its tab (nullptr, -1: none).
QTabBar *dockTabBar(const QMainWindow &window, const QDockWidget *dock, int *index);

} // namespace ronny::station

#endif
