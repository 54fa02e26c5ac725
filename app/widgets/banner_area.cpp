#include "widgets/banner_area.hpp"

#include <QEvent>

namespace ronny::widgets {

BannerArea::BannerArea(QWidget *parent) : QWidget(parent), layout_(new QVBoxLayout(this))
{
    layout_->setContentsMargins(0, 0, 0, 0);
    layout_->setSpacing(2);
    hide();
}

void BannerArea::addBanner(QWidget *banner)
{
    layout_->addWidget(banner);
    banner->installEventFilter(this);
    connect(banner, &QObject::destroyed, this, &BannerArea::updateVisibility, Qt::QueuedConnection);
    updateVisibility();
}

int BannerArea::visibleBannerCount() const
{
    int count = 0;
    for (int i = 0; i < layout_->count(); ++i) {
        QWidget *banner = layout_->itemAt(i)->widget();
        if (banner && !banner->isHidden()) {
            ++count;
        }
    }
    return count;
}

bool BannerArea::eventFilter(QObject *watched, QEvent *event)
{
    if (event->type() == QEvent::ShowToParent || event->type() == QEvent::HideToParent) {
        updateVisibility();
    }
    return QWidget::eventFilter(watched, event);
}

void BannerArea::updateVisibility() { setVisible(visibleBannerCount() > 0); }

} // namespace ronny::widgets
