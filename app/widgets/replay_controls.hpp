// The controls of a replay: play/pause, speed (0.25x to 64x), the seek bar
// (click to jump, marks for what happened) with the session clock, step to
// the next message, jump to start and end, and the damage the file had, if
// any. While the replay's file is still read through, they are disabled and
// the clock says how far the reading is; while a long seek is under way the
// clock says how far it is and Step waits for it.
#ifndef RONNY_WIDGETS_REPLAY_CONTROLS_HPP
#define RONNY_WIDGETS_REPLAY_CONTROLS_HPP

#include <QComboBox>
#include <QLabel>
#include <QPointer>
#include <QPushButton>
#include <QWidget>

#include "link/replay_link.hpp"
#include "widgets/clock_text.hpp"
#include "widgets/elided_label.hpp"
#include "widgets/replay_seek_bar.hpp"

namespace ronny::widgets {

class ReplayControls : public QWidget {
    Q_OBJECT
public:
    explicit ReplayControls(QWidget *parent = nullptr);

    // Controls this replay (nothing: disabled).
    void attach(link::ReplayLink *replay);
    bool isAttached() const { return !replay_.isNull(); }

    // "12:03.4": minutes, seconds and tenths of a session time (clock_text.hpp).
    static QString clockText(uint64_t timeUs) { return widgets::clockText(timeUs); }

    QPushButton *playButton() const { return play_; }
    QPushButton *stepButton() const { return step_; }
    QPushButton *startButton() const { return start_; }
    QPushButton *endButton() const { return end_; }
    QComboBox *speedBox() const { return speed_; }
    ReplaySeekBar *slider() const { return slider_; }
    QLabel *clockLabel() const { return clock_; }
    QLabel *damageLabel() const { return damage_; }

private:
    void showScanProgress(int percent);
    // "1:02.3 / 4:05.6": timeUs and the replay's length.
    QString positionText(uint64_t timeUs) const;
    void showPosition(quint64 timeUs);
    void showSeekProgress(int percent);
    void showSeekFinished();
    void showPlaying(bool playing);
    void showDamage();

    QPointer<link::ReplayLink> replay_;
    QPushButton *play_;
    QPushButton *step_;
    QPushButton *start_;
    QPushButton *end_;
    QComboBox *speed_;
    ReplaySeekBar *slider_;
    ElidedLabel *clock_;
    QLabel *damage_;
};

} // namespace ronny::widgets

#endif
