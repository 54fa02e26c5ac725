#include "widgets/link_banner.hpp"

#include "widgets/palette_colours.hpp"
#include "widgets/sentence.hpp"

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
            setText(tr("Link lost: %1").arg(asSentence(linkText_))); // the next attempt's time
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
        showBanner(tr("Link lost: %1 What you see is from before the loss.").arg(asSentence(linkText_)),
                   problemNoticeColours(parentPalette()));
        break;
    case model::Health::Live:
    case model::Health::Quiet:
        wasLive_ = true;
        if (wasLost_) {
            wasLost_ = false;
            showBanner(tr("Link back: %1").arg(asSentence(linkText_)), goodNewsNoticeColours(parentPalette()));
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

void LinkBanner::showBanner(const QString &text, const NoticeColours &colours)
{
    applyNoticeColours(*this, colours);
    setText(text);
    show();
}

// The theme's palette: the banner's own holds its notice colours.
QPalette LinkBanner::parentPalette() const { return parentWidget() ? parentWidget()->palette() : palette(); }

} // namespace ronny::widgets
