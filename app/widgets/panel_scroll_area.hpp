// A dock's panel in a scroll area that lays it out at its smallest height
// for the width, grown to the area: the panel scrolls only where even that
// does not fit.
//
// QScrollArea's own resizable mode lays a panel that has a height for its
// width (any word-wrapped label) out at its *preferred* height for the
// width, made of its children's size hints: a laptop's dock scrolled while
// the drawing or the plot could have shrunk to fit it.
#ifndef RONNY_WIDGETS_PANEL_SCROLL_AREA_HPP
#define RONNY_WIDGETS_PANEL_SCROLL_AREA_HPP

#include <QScrollArea>

namespace ronny::widgets {

class PanelScrollArea : public QScrollArea {
    Q_OBJECT
public:
    explicit PanelScrollArea(QWidget *panel, QWidget *parent = nullptr);

    // The panel's smallest size at `width`.
    QSize smallestPanelSize(int width) const;

protected:
    bool eventFilter(QObject *watched, QEvent *event) override;
    void resizeEvent(QResizeEvent *event) override;

private:
    void fitPanel();

    bool fitting_ = false;
};

} // namespace ronny::widgets

#endif
