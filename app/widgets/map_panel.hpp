// The map with what belongs around it: the coordinates and kind of the
// square under the mouse, the Reset map button and whether a new link keeps
// the map. The footer under the map shows only where it costs the map
// nothing (the map keeps its square size with it); otherwise the square
// under the mouse is the map's tooltip, and Reset and Keep are in the
// window's Map menu.
#ifndef RONNY_WIDGETS_MAP_PANEL_HPP
#define RONNY_WIDGETS_MAP_PANEL_HPP

#include <QCheckBox>
#include <QPushButton>
#include <QWidget>

#include "model/map_model.hpp"
#include "widgets/elided_label.hpp"
#include "widgets/map_view.hpp"

namespace ronny::widgets {

class MapPanel : public QWidget {
    Q_OBJECT
public:
    explicit MapPanel(model::MapModel &model, QWidget *parent = nullptr);

    MapView *view() const { return view_; }
    QString hoverText() const { return hoverLabel_->text(); }
    ElidedLabel *hoverLabel() const { return hoverLabel_; }
    QPushButton *resetButton() const { return resetButton_; }
    // "Keep the map on a new link": what a new session does with the map.
    QCheckBox *keepMapBox() const { return keepMapBox_; }
    bool showsFooter() const { return !footer_->isHidden(); }

protected:
    void resizeEvent(QResizeEvent *event) override;

private:
    void showHovered(std::optional<QPoint> cell);
    void placeFooter();

    model::MapModel &model_;
    std::optional<QPoint> hovered_;
    MapView *view_;
    ElidedLabel *hoverLabel_;
    ElidedLabel *summaryLabel_;
    QPushButton *resetButton_;
    QCheckBox *keepMapBox_;
    QWidget *footer_;
};

} // namespace ronny::widgets

#endif
