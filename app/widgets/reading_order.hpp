// The controls of a panel in the order the eye reads them: rows top to
// bottom, each row left to right. The window chains Tab through panels in
// this order, so Tab follows what the user sees whatever the panel's
// widgets were created in.
#ifndef RONNY_WIDGETS_READING_ORDER_HPP
#define RONNY_WIDGETS_READING_ORDER_HPP

#include <QList>

class QWidget;

namespace ronny::widgets {

// `panel` itself when it takes Tab focus, else its descendants that do
// (laid out, not hidden by their parents), in reading order. Widgets whose
// vertical centres lie within half a row of each other share a row.
QList<QWidget *> readingOrder(QWidget *panel);

} // namespace ronny::widgets

#endif
