// The seek bar of a replay: a slider over the session's length where a
// click anywhere jumps there (not a page step, as a plain slider does), with
// marks for the moments a replay is watched for (ReplayMark: the session's
// mission timeline, the same events as the window's event list), each drawn
// as a coloured tick whose tool tip says what happened.
#ifndef RONNY_WIDGETS_REPLAY_SEEK_BAR_HPP
#define RONNY_WIDGETS_REPLAY_SEEK_BAR_HPP

#include <QSlider>
#include <vector>

#include "link/replay_marks.hpp"

namespace ronny::widgets {

class ReplaySeekBar : public QSlider {
    Q_OBJECT
public:
    explicit ReplaySeekBar(QWidget *parent = nullptr);

    // Marks with their slider values (the slider counts usPerStep each).
    void setMarks(const std::vector<link::ReplayMark> &marks, uint64_t usPerStep);
    const std::vector<link::ReplayMark> &marks() const { return marks_; }

    // The x of a slider value on the groove, and the value under an x.
    int xOfValue(int value) const;
    int valueAtX(int x) const;

    static QColor markColour(link::ReplayMark::Kind kind);
    // The tooltip at x: the mark there in words (describeMark), or nothing.
    QString toolTipNear(int x) const;

protected:
    void mousePressEvent(QMouseEvent *event) override;
    void paintEvent(QPaintEvent *event) override;
    bool event(QEvent *event) override;

private:
    QRect grooveRect() const;
    int handleLength() const;
    // The mark nearest to x within a few pixels (nullptr when none).
    const link::ReplayMark *markNear(int x) const;

    std::vector<link::ReplayMark> marks_;
    uint64_t usPerStep_ = 1;
};

} // namespace ronny::widgets

#endif
