#include "widgets/focus_ring.hpp"

#include <QApplication>
#include <QEvent>
#include <QPainter>

#include "widgets/palette_colours.hpp"

namespace ronny::widgets {

FocusRing::FocusRing(QWidget *window) : QWidget(window)
{
    setObjectName(QStringLiteral("focusRing"));
    setAttribute(Qt::WA_TransparentForMouseEvents);
    setAttribute(Qt::WA_NoSystemBackground);
    setFocusPolicy(Qt::NoFocus);
    hide();
    connect(qApp, &QApplication::focusChanged, this, [this](QWidget *, QWidget *now) { follow(now); });
}

// The focused widget and each of its parents up to the window: a move or a
// resize of any of them (a scroll, a dock resized) moves the widget.
void FocusRing::watch(QWidget *widget, bool on)
{
    for (QWidget *up = widget; up && up != parentWidget(); up = up->parentWidget()) {
        if (on) {
            up->installEventFilter(this);
        } else {
            up->removeEventFilter(this);
        }
    }
}

void FocusRing::follow(QWidget *focused)
{
    if (target_) {
        watch(target_, false);
    }
    const bool inWindow = focused && focused != this && focused->window() == parentWidget();
    target_ = inWindow ? focused : nullptr;
    if (target_) {
        watch(target_, true);
    }
    place();
}

bool FocusRing::eventFilter(QObject *watched, QEvent *event)
{
    switch (event->type()) {
    case QEvent::Move:
    case QEvent::Resize:
    case QEvent::Show:
    case QEvent::Hide:
    case QEvent::ParentChange:
        place();
        break;
    default:
        break;
    }
    return QWidget::eventFilter(watched, event);
}

// Around the part of the widget that can be seen (a scrolled-away part has
// no ring), inside the window.
void FocusRing::place()
{
    if (!target_ || !target_->isVisible()) {
        hide();
        return;
    }
    const QRect seen = target_->visibleRegion().boundingRect();
    if (seen.isEmpty()) {
        hide();
        return;
    }
    const QRect inWindow(target_->mapTo(parentWidget(), seen.topLeft()), seen.size());
    setGeometry(inWindow.adjusted(-kWidth, -kWidth, kWidth, kWidth).intersected(parentWidget()->rect()));
    // The ring alone: the widget inside repaints without it.
    const QRect all(QPoint(), size());
    setMask(QRegion(all).subtracted(QRegion(all.adjusted(kWidth, kWidth, -kWidth, -kWidth))));
    raise();
    show();
    update();
}

void FocusRing::paintEvent(QPaintEvent *)
{
    QPainter painter(this);
    paintFrame(painter, rect(), kWidth, parentWidget()->palette().color(QPalette::Highlight));
}

} // namespace ronny::widgets
