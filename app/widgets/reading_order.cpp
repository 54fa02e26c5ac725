#include "widgets/reading_order.hpp"

#include <QWidget>
#include <algorithm>

namespace ronny::widgets {

namespace {
bool takesTab(const QWidget *widget) { return (widget->focusPolicy() & Qt::TabFocus) == Qt::TabFocus; }

// A focus proxy's owner is reached through the proxy's owner only: a
// combo's line edit is the combo's.
bool ownedByAnother(const QWidget *widget, const QWidget *panel)
{
    for (const QWidget *up = widget->parentWidget(); up && up != panel; up = up->parentWidget()) {
        if (takesTab(up) || up->focusProxy()) {
            return true;
        }
    }
    return false;
}

struct Placed {
    QWidget *widget;
    QRect rect; // in the panel's coordinates
};
} // namespace

QList<QWidget *> readingOrder(QWidget *panel)
{
    if (takesTab(panel)) {
        return {panel};
    }
    std::vector<Placed> placed;
    for (QWidget *child : panel->findChildren<QWidget *>()) {
        if (takesTab(child) && !child->isWindow() && !ownedByAnother(child, panel) &&
            child->isVisibleTo(panel)) {
            placed.push_back({child, QRect(child->mapTo(panel, QPoint(0, 0)), child->size())});
        }
    }
    std::stable_sort(placed.begin(), placed.end(),
                     [](const Placed &a, const Placed &b) { return a.rect.center().y() < b.rect.center().y(); });
    // Rows: a widget joins the row above while its centre is within half of
    // the row's first widget's height.
    QList<QWidget *> order;
    for (std::size_t rowStart = 0; rowStart < placed.size();) {
        std::size_t rowEnd = rowStart + 1;
        const int tolerance = std::max(4, placed[rowStart].rect.height() / 2);
        while (rowEnd < placed.size() &&
               placed[rowEnd].rect.center().y() - placed[rowStart].rect.center().y() <= tolerance) {
            ++rowEnd;
        }
        std::stable_sort(placed.begin() + static_cast<std::ptrdiff_t>(rowStart),
                         placed.begin() + static_cast<std::ptrdiff_t>(rowEnd),
                         [](const Placed &a, const Placed &b) { return a.rect.left() < b.rect.left(); });
        for (std::size_t i = rowStart; i < rowEnd; ++i) {
            order << placed[i].widget;
        }
        rowStart = rowEnd;
    }
    return order;
}

} // namespace ronny::widgets
