#include "window_checks.hpp"

#include <QAbstractScrollArea>
#include <QWidget>

namespace ronny::test {

QRect rectIn(const QWidget *widget, const QWidget *window)
{
    return QRect(widget->mapTo(window, QPoint(0, 0)), widget->size());
}

::testing::AssertionResult fullyShown(const QWidget *widget, const QWidget *window, const char *what)
{
    if (!widget->isVisible()) {
        return ::testing::AssertionFailure() << what << " is hidden";
    }
    const QRect rect = rectIn(widget, window);
    if (!window->rect().contains(rect)) {
        return ::testing::AssertionFailure() << what << " at " << rect.x() << "," << rect.y() << " " << rect.width()
                                             << "x" << rect.height() << " is not inside the window";
    }
    for (const QWidget *up = widget->parentWidget(); up && up != window; up = up->parentWidget()) {
        if (const auto *area = qobject_cast<const QAbstractScrollArea *>(up)) {
            if (!rectIn(area->viewport(), window).contains(rect)) {
                return ::testing::AssertionFailure() << what << " is partly scrolled away";
            }
        }
    }
    return ::testing::AssertionSuccess();
}

} // namespace ronny::test
