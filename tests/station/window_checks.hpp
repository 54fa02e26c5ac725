// Checks on where a window's widgets are, shared by the offscreen layout
// tests and the tests under a real X server.
#ifndef RONNY_TESTS_STATION_WINDOW_CHECKS_HPP
#define RONNY_TESTS_STATION_WINDOW_CHECKS_HPP

#include <QRect>
#include <gtest/gtest.h>

class QWidget;

namespace ronny::test {

// `widget`'s rectangle in `window`'s coordinates.
QRect rectIn(const QWidget *widget, const QWidget *window);
// Shown, fully inside the window, and not cut by a scroll area around it.
::testing::AssertionResult fullyShown(const QWidget *widget, const QWidget *window, const char *what);

} // namespace ronny::test

#endif
