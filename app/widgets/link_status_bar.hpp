// The status bar's link figures: state, health with the age of the last
// message, bytes per second in and out, messages per second and decoder
// errors (the kinds that happened), suspect frames. On a narrow screen each text is elided,
// with the whole text in its tooltip.
#ifndef RONNY_WIDGETS_LINK_STATUS_BAR_HPP
#define RONNY_WIDGETS_LINK_STATUS_BAR_HPP

#include <QWidget>

#include "link/link_state.hpp"
#include "model/link_health.hpp"
#include "model/link_stats.hpp"
#include "widgets/elided_label.hpp"

namespace ronny::widgets {

class LinkStatusBar : public QWidget {
    Q_OBJECT
public:
    LinkStatusBar(const model::LinkStats &stats, const model::LinkHealth &health, QWidget *parent = nullptr);

    void showState(link::LinkState state);
    QString stateText() const { return state_->text(); }
    // "live · last message 0.2 s ago", "quiet · ...", "lost · ...".
    QString healthText() const { return health_->text(); }
    QString trafficText() const { return traffic_->text(); }
    QString errorsText() const { return errors_->text(); }
    QString suspectText() const { return suspect_->text(); }
    QList<ElidedLabel *> labels() const { return {state_, health_, traffic_, errors_, suspect_}; }

private:
    void refresh();
    void refreshHealth();

    const model::LinkStats &stats_;
    const model::LinkHealth &linkHealth_;
    ElidedLabel *state_;
    ElidedLabel *health_;
    ElidedLabel *traffic_;
    ElidedLabel *errors_;
    ElidedLabel *suspect_;
};

} // namespace ronny::widgets

#endif
