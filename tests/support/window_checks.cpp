#include "tests/support/window_checks.hpp"

#include <QAbstractScrollArea>
#include <QWidget>
#include <algorithm>
#include <cmath>

#include "widgets/robot_drawing.hpp"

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

::testing::AssertionResult textsApart(const widgets::RobotDrawing &drawing)
{
    const auto texts = drawing.texts();
    const QRectF body = drawing.bodyRect();
    const auto described = [](const widgets::RobotDrawing::Text &text) {
        return "\"" + text.text.toStdString() + "\" at " + std::to_string(text.box.x()) + "," +
               std::to_string(text.box.y()) + " " + std::to_string(text.box.width()) + "x" +
               std::to_string(text.box.height());
    };
    for (size_t i = 0; i < texts.size(); ++i) {
        const QRectF box = texts[i].box;
        if (!QRectF(drawing.rect()).contains(box)) {
            return ::testing::AssertionFailure() << described(texts[i]) << " is not inside the drawing";
        }
        // The box's point nearest the body's centre lies outside the body.
        const QPointF nearest(std::clamp(body.center().x(), box.left(), box.right()),
                              std::clamp(body.center().y(), box.top(), box.bottom()));
        const QPointF offset = nearest - body.center();
        if (std::hypot(offset.x(), offset.y()) < body.width() / 2.0) {
            return ::testing::AssertionFailure() << described(texts[i]) << " covers the body";
        }
        for (size_t j = i + 1; j < texts.size(); ++j) {
            if (box.intersects(texts[j].box)) {
                return ::testing::AssertionFailure() << described(texts[i]) << " overlaps " << described(texts[j]);
            }
        }
    }
    return ::testing::AssertionSuccess();
}

} // namespace ronny::test
