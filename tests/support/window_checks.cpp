#include "tests/support/window_checks.hpp"

#include <QAbstractScrollArea>
#include <QDockWidget>
#include <QLabel>
#include <QMainWindow>
#include <QScrollBar>
#include <QStyle>
#include <QTabBar>
#include <QWidget>
#include <algorithm>
#include <cmath>

#include "widgets/elided_label.hpp"
#include "widgets/robot_drawing.hpp"
#include "widgets/sensor_plot.hpp"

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

::testing::AssertionResult noLabelCut(const QWidget &window)
{
    QStringList cut;
    for (const QLabel *label : window.findChildren<QLabel *>()) {
        if (!label->isVisibleTo(&window) || label->text().isEmpty() || label->wordWrap() ||
            label->visibleRegion().isEmpty()) {
            continue;
        }
        if (const auto *elided = qobject_cast<const widgets::ElidedLabel *>(label)) {
            if (elided->isElided() && !elided->toolTip().contains(elided->text())) {
                cut << QStringLiteral("elided without the text in its tooltip: \"%1\"").arg(elided->text());
            }
            continue;
        }
        const int needed = label->minimumSizeHint().width();
        if (label->width() < needed) {
            cut << QStringLiteral("\"%1\" is %2 px wide, needs %3").arg(label->text()).arg(label->width()).arg(needed);
        }
    }
    if (cut.isEmpty()) {
        return ::testing::AssertionSuccess();
    }
    return ::testing::AssertionFailure() << "cut: " << cut.join(QStringLiteral("; ")).toStdString();
}

QStringList sidewaysScrolling(const QWidget &window)
{
    QStringList found;
    for (const QAbstractScrollArea *area : window.findChildren<QAbstractScrollArea *>()) {
        if (area->isVisibleTo(&window) && !area->visibleRegion().isEmpty() &&
            area->horizontalScrollBar()->isVisibleTo(&window)) {
            const QDockWidget *dock = nullptr;
            for (const QObject *up = area; up && !dock; up = up->parent()) {
                dock = qobject_cast<const QDockWidget *>(up);
            }
            found << QStringLiteral("%1 in %2 (%3 px wide, its content %4 px)")
                         .arg(QString::fromLatin1(area->metaObject()->className()),
                              dock ? dock->objectName() : QStringLiteral("the window"))
                         .arg(area->viewport()->width())
                         .arg(area->horizontalScrollBar()->maximum() + area->viewport()->width());
        }
    }
    return found;
}

::testing::AssertionResult axisLabelsApart(const widgets::SensorPlot &plot)
{
    const auto labels = plot.axisLabels(plot.size());
    const auto described = [](const widgets::SensorPlot::AxisLabel &label) {
        return "\"" + label.text.toStdString() + "\" at " + std::to_string(label.box.x()) + "," +
               std::to_string(label.box.y()) + " " + std::to_string(label.box.width()) + "x" +
               std::to_string(label.box.height());
    };
    const QFontMetricsF metrics(plot.font());
    for (size_t i = 0; i < labels.size(); ++i) {
        const QRectF box = labels[i].box;
        // Checked against the font, not the box the plot chose.
        if (box.width() + 0.5 < metrics.horizontalAdvance(labels[i].text) || box.height() + 0.5 < metrics.height()) {
            return ::testing::AssertionFailure() << described(labels[i]) << " is smaller than its text";
        }
        if (!QRectF(plot.rect()).contains(box)) {
            return ::testing::AssertionFailure() << described(labels[i]) << " is not inside the plot of "
                                                 << plot.width() << "x" << plot.height();
        }
        for (size_t j = i + 1; j < labels.size(); ++j) {
            if (box.intersects(labels[j].box)) {
                return ::testing::AssertionFailure() << described(labels[i]) << " overlaps " << described(labels[j]);
            }
        }
    }
    return ::testing::AssertionSuccess();
}

::testing::AssertionResult dockTabsWhole(const QMainWindow &window)
{
    QStringList cut;
    for (const QTabBar *bar : window.findChildren<QTabBar *>(Qt::FindDirectChildrenOnly)) {
        if (!bar->isVisible()) {
            continue;
        }
        const int padding = bar->style()->pixelMetric(QStyle::PM_TabBarTabHSpace, nullptr, bar);
        for (int tab = 0; tab < bar->count(); ++tab) {
            const int needed = bar->fontMetrics().horizontalAdvance(bar->tabText(tab)) + padding;
            if (bar->tabRect(tab).width() < needed) {
                cut << QStringLiteral("\"%1\" in %2 px, needs %3").arg(bar->tabText(tab)).arg(bar->tabRect(tab).width())
                           .arg(needed);
            }
        }
    }
    if (cut.isEmpty()) {
        return ::testing::AssertionSuccess();
    }
    return ::testing::AssertionFailure() << "dock tabs cut: " << cut.join(QStringLiteral("; ")).toStdString();
}

} // namespace ronny::test
