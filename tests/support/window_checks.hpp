// Checks on where a window's widgets are, shared by the offscreen layout
// tests and the tests under a real X server.
#ifndef RONNY_TESTS_SUPPORT_WINDOW_CHECKS_HPP
#define RONNY_TESTS_SUPPORT_WINDOW_CHECKS_HPP

#include <QRect>
#include <gtest/gtest.h>

class QWidget;

namespace ronny::widgets {
class RobotDrawing;
}

namespace ronny::test {

// `widget`'s rectangle in `window`'s coordinates.
QRect rectIn(const QWidget *widget, const QWidget *window);
// Shown, fully inside the window, and not cut by a scroll area around it.
::testing::AssertionResult fullyShown(const QWidget *widget, const QWidget *window, const char *what);

// The robot drawing's distance texts lie inside it, apart from each other
// and off the round body.
::testing::AssertionResult textsApart(const widgets::RobotDrawing &drawing);

} // namespace ronny::test

#endif
