// A banner across the window that says when the link to the robot is lost
// (with the cause the link gives) and, for a few seconds, when it is back.
// Hidden while the link is healthy or closed by the user.
#ifndef RONNY_WIDGETS_LINK_BANNER_HPP
#define RONNY_WIDGETS_LINK_BANNER_HPP

#include <QLabel>
#include <QTimer>

#include "session/session.hpp"
#include "widgets/palette_colours.hpp"

namespace ronny::widgets {

class LinkBanner : public QLabel {
    Q_OBJECT
public:
    // How long "link back" stays up.
    static constexpr int kBackShownMs = 5000;

    explicit LinkBanner(session::Session &session, QWidget *parent = nullptr);

private:
    void followHealth(model::Health health);
    void showBanner(const QString &text, const NoticeColours &colours);
    QPalette parentPalette() const;

    QString linkText_;
    bool wasLost_ = false;
    // The link has been live since it was opened: only such a link can be
    // lost (a port that never opened is the open-failure banner's news).
    bool wasLive_ = false;
    QTimer hideTimer_;
};

} // namespace ronny::widgets

#endif
