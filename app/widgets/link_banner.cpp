#include "widgets/link_banner.hpp"

namespace ronny::widgets {

LinkBanner::LinkBanner(session::Session &session, QWidget *parent) : QLabel(parent), hideTimer_(this)
{
    setObjectName(QStringLiteral("linkBanner"));
    setWordWrap(true);
    setMargin(6);
    setAutoFillBackground(true);
    hideTimer_.setSingleShot(true);
    connect(&hideTimer_, &QTimer::timeout, this, &QWidget::hide);
    connect(&session, &session::Session::stateChanged, this, [this](link::LinkState, const QString &text) {
        linkText_ = text;
        if (wasLost_ && !isHidden()) {
            setText(tr("Link lost: %1").arg(linkText_)); // the next attempt's time
        }
    });
    connect(&session.models().health(), &model::LinkHealth::healthChanged, this, &LinkBanner::followHealth);
    hide();
}

void LinkBanner::followHealth(model::Health health)
{
    switch (health) {
    case model::Health::Lost:
        if (!wasLive_) {
            break;
        }
        wasLost_ = true;
        hideTimer_.stop();
        showBanner(tr("Link lost: %1 What you see is from before the loss.").arg(linkText_),
                   QColor(250, 215, 210));
        break;
    case model::Health::Live:
    case model::Health::Quiet:
        wasLive_ = true;
        if (wasLost_) {
            wasLost_ = false;
            showBanner(tr("Link back: %1").arg(linkText_), QColor(215, 240, 215));
            hideTimer_.start(kBackShownMs);
        }
        break;
    case model::Health::NoLink:
        wasLost_ = false;
        wasLive_ = false;
        hideTimer_.stop();
        hide();
        break;
    }
}

void LinkBanner::showBanner(const QString &text, const QColor &colour)
{
    QPalette colours = palette();
    colours.setColor(QPalette::Window, colour);
    colours.setColor(QPalette::WindowText, Qt::black);
    setPalette(colours);
    setText(text);
    show();
}

} // namespace ronny::widgets
