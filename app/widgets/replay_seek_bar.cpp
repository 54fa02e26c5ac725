#include "widgets/replay_seek_bar.hpp"

#include <QHelpEvent>
#include <QMouseEvent>
#include <QPainter>
#include <QStyleOptionSlider>
#include <QToolTip>
#include <cstdlib>

namespace ronny::widgets {

namespace {
constexpr int kMarkWidth = 2;
constexpr int kMarkHoverPixels = 4;
} // namespace

ReplaySeekBar::ReplaySeekBar(QWidget *parent) : QSlider(Qt::Horizontal, parent)
{
    setMouseTracking(true);
}

QColor ReplaySeekBar::markColour(link::ReplayMark::Kind kind)
{
    switch (kind) {
    case link::ReplayMark::Kind::Mission: return QColor(0x17, 0xbe, 0xcf);
    case link::ReplayMark::Kind::ModeChange: return QColor(0x1f, 0x77, 0xb4);
    case link::ReplayMark::Kind::GoalFound: return QColor(0x2c, 0xa0, 0x2c);
    case link::ReplayMark::Kind::LinkLoss: return QColor(0xff, 0x7f, 0x0e);
    case link::ReplayMark::Kind::Collision: return QColor(0xd6, 0x27, 0x28);
    case link::ReplayMark::Kind::SuspectFrames: return QColor(0xe3, 0x77, 0xc2);
    case link::ReplayMark::Kind::DecoderError: return QColor(0xd6, 0x27, 0x28);
    case link::ReplayMark::Kind::Damage: return QColor(0x8c, 0x2d, 0x4b);
    }
    return Qt::black;
}

void ReplaySeekBar::setMarks(const std::vector<link::ReplayMark> &marks, uint64_t usPerStep)
{
    marks_ = marks;
    usPerStep_ = usPerStep == 0 ? 1 : usPerStep;
    update();
}

QRect ReplaySeekBar::grooveRect() const
{
    QStyleOptionSlider option;
    initStyleOption(&option);
    return style()->subControlRect(QStyle::CC_Slider, &option, QStyle::SC_SliderGroove, this);
}

int ReplaySeekBar::handleLength() const
{
    QStyleOptionSlider option;
    initStyleOption(&option);
    return style()->subControlRect(QStyle::CC_Slider, &option, QStyle::SC_SliderHandle, this).width();
}

int ReplaySeekBar::xOfValue(int value) const
{
    const QRect groove = grooveRect();
    const int span = groove.width() - handleLength();
    return groove.x() + handleLength() / 2 +
           QStyle::sliderPositionFromValue(minimum(), maximum(), value, std::max(span, 0));
}

int ReplaySeekBar::valueAtX(int x) const
{
    const QRect groove = grooveRect();
    const int span = groove.width() - handleLength();
    return QStyle::sliderValueFromPosition(minimum(), maximum(), x - groove.x() - handleLength() / 2,
                                           std::max(span, 0));
}

void ReplaySeekBar::mousePressEvent(QMouseEvent *event)
{
    if (event->button() == Qt::LeftButton && isEnabled()) {
        // Jump first: the press then grabs the handle now under the pointer,
        // so the same press can go on dragging.
        setValue(valueAtX(event->position().toPoint().x()));
    }
    QSlider::mousePressEvent(event);
}

void ReplaySeekBar::paintEvent(QPaintEvent *event)
{
    QSlider::paintEvent(event);
    if (marks_.empty() || maximum() <= minimum()) {
        return;
    }
    QPainter painter(this);
    const QRect groove = grooveRect();
    const int top = std::max(0, groove.top() - 3);
    const int height = std::min(this->height(), groove.height() + 6);
    for (const link::ReplayMark &mark : marks_) {
        const int x = xOfValue(static_cast<int>(mark.timeUs / usPerStep_));
        painter.fillRect(QRect(x - kMarkWidth / 2, top, kMarkWidth, height), markColour(mark.kind));
    }
}

const link::ReplayMark *ReplaySeekBar::markNear(int x) const
{
    const link::ReplayMark *nearest = nullptr;
    int distance = kMarkHoverPixels + 1;
    for (const link::ReplayMark &mark : marks_) {
        const int d = std::abs(xOfValue(static_cast<int>(mark.timeUs / usPerStep_)) - x);
        if (d < distance) {
            distance = d;
            nearest = &mark;
        }
    }
    return nearest;
}

QString ReplaySeekBar::toolTipNear(int x) const
{
    const link::ReplayMark *mark = markNear(x);
    return mark ? link::describeMark(*mark) : QString();
}

bool ReplaySeekBar::event(QEvent *event)
{
    if (event->type() == QEvent::ToolTip) {
        const auto *help = static_cast<QHelpEvent *>(event);
        const QString tip = toolTipNear(help->pos().x());
        if (!tip.isEmpty()) {
            QToolTip::showText(help->globalPos(), tip, this);
        } else {
            QToolTip::hideText();
        }
        return true;
    }
    return QSlider::event(event);
}

} // namespace ronny::widgets
