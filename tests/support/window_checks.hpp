// Checks on where a window's widgets are, shared by the offscreen layout
// tests and the tests under a real X server.
#ifndef RONNY_TESTS_SUPPORT_WINDOW_CHECKS_HPP
#define RONNY_TESTS_SUPPORT_WINDOW_CHECKS_HPP

#include <QRect>
#include <QStringList>
#include <gtest/gtest.h>

class QMainWindow;
class QWidget;

namespace ronny::widgets {
class RobotDrawing;
class SensorPlot;
}

namespace ronny::test {

// `widget`'s rectangle in `window`'s coordinates.
QRect rectIn(const QWidget *widget, const QWidget *window);
// Shown, fully inside the window, and not cut by a scroll area around it.
::testing::AssertionResult fullyShown(const QWidget *widget, const QWidget *window, const char *what);

// The robot drawing's distance texts lie inside it, apart from each other
// and off the round body.
::testing::AssertionResult textsApart(const widgets::RobotDrawing &drawing);

// Every shown one-line label of `window` is as wide as its text, or an
// ElidedLabel that elides with the whole text in its tooltip.
::testing::AssertionResult noLabelCut(const QWidget &window);
// The visible scroll areas of `window` that scroll sideways, described.
QStringList sidewaysScrolling(const QWidget &window);
// The plot's axis texts lie inside it and apart from each other.
::testing::AssertionResult axisLabelsApart(const widgets::SensorPlot &plot);
// Every dock tab of `window` shows its whole title.
::testing::AssertionResult dockTabsWhole(const QMainWindow &window);

} // namespace ronny::test

#endif
