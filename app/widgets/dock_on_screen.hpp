// Docks that float must stay where the user can reach them: a floated dock
// (or one restored floating from another screen set-up) is moved fully onto
// the screen nearest to it, and raised in front of the main window. A dock
// behind another in a tab group comes to the front when the keyboard focus
// enters it (Tab), so the focused control is always seen.
#ifndef RONNY_WIDGETS_DOCK_ON_SCREEN_HPP
#define RONNY_WIDGETS_DOCK_ON_SCREEN_HPP

#include <QRect>

class QDockWidget;

namespace ronny::widgets {

// `window` moved and shrunk as little as possible to lie inside `screen`.
QRect fittedInto(const QRect &window, const QRect &screen);

// Brings `dock` on screen and in front now (when it floats) and each time
// it starts floating; raises it in its tab group when the focus enters it.
void keepDockOnScreen(QDockWidget *dock);

} // namespace ronny::widgets

#endif
