// The status bar's link figures: state, bytes per second in and out, messages
// per second and decoder errors by kind.
#ifndef RONNY_WIDGETS_LINK_STATUS_BAR_HPP
#define RONNY_WIDGETS_LINK_STATUS_BAR_HPP

#include <QLabel>
#include <QWidget>

#include "link/link_state.hpp"
#include "model/link_stats.hpp"

namespace ronny::widgets {

class LinkStatusBar : public QWidget {
    Q_OBJECT
public:
    explicit LinkStatusBar(const model::LinkStats &stats, QWidget *parent = nullptr);

    void showState(link::LinkState state);
    QString stateText() const { return state_->text(); }
    QString trafficText() const { return traffic_->text(); }
    QString errorsText() const { return errors_->text(); }

private:
    void refresh();

    const model::LinkStats &stats_;
    QLabel *state_;
    QLabel *traffic_;
    QLabel *errors_;
};

} // namespace ronny::widgets

#endif
