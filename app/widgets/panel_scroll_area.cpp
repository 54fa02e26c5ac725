#include "widgets/panel_scroll_area.hpp"

#include <QEvent>
#include <QLayout>
#include <QScrollBar>
#include <algorithm>

namespace ronny::widgets {

PanelScrollArea::PanelScrollArea(QWidget *panel, QWidget *parent) : QScrollArea(parent)
{
    setWidget(panel);
    setWidgetResizable(false); // fitPanel() sizes it
    setFrameShape(QFrame::NoFrame);
    setFocusPolicy(Qt::NoFocus); // its content takes the focus
    panel->installEventFilter(this);
    viewport()->installEventFilter(this);
}

QSize PanelScrollArea::smallestPanelSize(int width) const
{
    const QWidget *panel = widget();
    QSize smallest = panel->minimumSizeHint().expandedTo(panel->minimumSize());
    smallest.setWidth(std::max(smallest.width(), width));
    if (const QLayout *layout = panel->layout(); layout && layout->hasHeightForWidth()) {
        smallest.setHeight(std::max(smallest.height(), layout->minimumHeightForWidth(smallest.width())));
    }
    return smallest;
}

void PanelScrollArea::fitPanel()
{
    if (fitting_ || !widget()) {
        return;
    }
    fitting_ = true;
    // At the viewport's width; once a vertical scroll bar is needed it
    // narrows the viewport, and the panel is fitted to what is left.
    for (int pass = 0; pass < 2; ++pass) {
        const QSize smallest = smallestPanelSize(viewport()->width());
        widget()->resize(smallest.expandedTo(viewport()->size()));
    }
    fitting_ = false;
}

bool PanelScrollArea::eventFilter(QObject *watched, QEvent *event)
{
    const bool panelChanged = watched == widget() && event->type() == QEvent::LayoutRequest;
    const bool viewportResized = watched == viewport() && event->type() == QEvent::Resize;
    const bool result = QScrollArea::eventFilter(watched, event);
    if (panelChanged || viewportResized) {
        fitPanel();
    }
    return result;
}

void PanelScrollArea::resizeEvent(QResizeEvent *event)
{
    QScrollArea::resizeEvent(event);
    fitPanel();
}

} // namespace ronny::widgets
