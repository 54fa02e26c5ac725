#include "widgets/map_panel.hpp"

#include <QCoreApplication>
#include <QHBoxLayout>
#include <QLayout>
#include <QVBoxLayout>
#include <algorithm>

namespace ronny::widgets {

namespace {
QString cellKind(const model::MapModel &model, QPoint cell)
{
    QStringList kinds;
    if (model.robot() == cell) {
        kinds << QCoreApplication::translate("MapPanel", "robot");
    }
    if (model.goal() == cell) {
        kinds << QCoreApplication::translate("MapPanel", "goal");
    }
    switch (model.cell(cell)) {
    case model::CellState::Unexplored:
        kinds << (model.seenWall(cell) ? QCoreApplication::translate("MapPanel", "wall seen by the station (not reported by the robot)")
                                       : QCoreApplication::translate("MapPanel", "unexplored"));
        break;
    case model::CellState::Drivable: kinds << QCoreApplication::translate("MapPanel", "drivable"); break;
    case model::CellState::Wall: kinds << QCoreApplication::translate("MapPanel", "wall"); break;
    }
    return kinds.join(QStringLiteral(", "));
}
} // namespace

MapPanel::MapPanel(model::MapModel &model, QWidget *parent)
    : QWidget(parent), model_(model), view_(new MapView(model, this)),
      hoverLabel_(new ElidedLabel(this)), summaryLabel_(new ElidedLabel(this)),
      resetButton_(new QPushButton(tr("Reset map"), this)),
      keepMapBox_(new QCheckBox(tr("Keep on new link"), this)), footer_(new QWidget(this))
{
    keepMapBox_->setToolTip(tr("When a link is opened, keep the map of the previous session (the robot "
                               "sends its map again only at the end of a mission)"));
    keepMapBox_->setFocusPolicy(Qt::NoFocus);
    resetButton_->setToolTip(tr("Forget every square received so far, the walls the station saw and the path"));
    resetButton_->setFocusPolicy(Qt::NoFocus);
    connect(resetButton_, &QPushButton::clicked, &model_, &model::MapModel::reset);
    connect(view_, &MapView::hoveredCellChanged, this, &MapPanel::showHovered);
    connect(&model_, &model::MapModel::changed, this, [this] {
        showHovered(hovered_); // the square under the mouse may have changed kind
        const int seen = model_.seenWallCount();
        summaryLabel_->setText(tr("%1 drivable, %2 walls%3%4")
                                   .arg(model_.count(model::CellState::Drivable))
                                   .arg(model_.count(model::CellState::Wall))
                                   .arg(seen > 0 ? tr(", %1 seen by the station").arg(seen) : QString())
                                   .arg(model_.goal() ? tr(", goal found") : QString()));
    });
    showHovered(std::nullopt);

    // The footer never makes the map wider than it is high: the hover text
    // has a row of its own, as wide as the map, and on a screen narrower
    // than 1024 pixels it and the summary are elided (the tooltip has all).
    for (QWidget *child : {static_cast<QWidget *>(hoverLabel_), static_cast<QWidget *>(summaryLabel_),
                           static_cast<QWidget *>(resetButton_), static_cast<QWidget *>(keepMapBox_)}) {
        child->setParent(footer_);
    }
    auto *counts = new QHBoxLayout;
    counts->addWidget(summaryLabel_, 1);
    counts->addWidget(resetButton_);
    counts->addWidget(keepMapBox_);
    auto *footerLayout = new QVBoxLayout(footer_);
    footerLayout->setContentsMargins(0, 0, 0, 0);
    footerLayout->addWidget(hoverLabel_);
    footerLayout->addLayout(counts);
    auto *layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->addWidget(view_, 1);
    layout->addWidget(footer_);
}

// The map's squares are whole pixels: the footer shows when the map's
// squares keep their size with it under them.
void MapPanel::placeFooter()
{
    constexpr int kWindow = model::MapWindow::kWindowSize;
    const int spacing = layout()->spacing();
    const int without = std::min(width(), height()) / kWindow;
    const int with = std::min(width(), height() - footer_->sizeHint().height() - spacing) / kWindow;
    const bool show = with >= without;
    if (show == footer_->isHidden()) {
        footer_->setVisible(show);
        showHovered(hovered_);
    }
}

void MapPanel::resizeEvent(QResizeEvent *event)
{
    QWidget::resizeEvent(event);
    placeFooter();
}

void MapPanel::showHovered(std::optional<QPoint> cell)
{
    hovered_ = cell;
    const QString text = cell ? tr("x %1, y %2: %3").arg(cell->x()).arg(cell->y()).arg(cellKind(model_, *cell))
                              : tr("Point at a square for its coordinates.");
    hoverLabel_->setText(text);
    // Without the footer the square under the mouse is the map's tooltip.
    view_->setToolTip(!footer_->isHidden() || !cell ? QString() : text);
}

} // namespace ronny::widgets
