// The keyboard focus made visible on every widget of a window: a ring in
// the palette's highlight colour drawn around whatever has the focus, the
// widgets that draw no focus of their own (the map, the pad, the plot, a
// dock's tab bar) as well as buttons and fields. It lies over the window,
// lets every mouse event through, and follows the focused widget as it
// moves, resizes, scrolls or hides.
#ifndef RONNY_WIDGETS_FOCUS_RING_HPP
#define RONNY_WIDGETS_FOCUS_RING_HPP

#include <QPointer>
#include <QWidget>

namespace ronny::widgets {

class FocusRing : public QWidget {
    Q_OBJECT
public:
    // The ring's width in pixels, drawn just outside the focused widget.
    static constexpr int kWidth = 2;

    // Shows the focus of the widgets in `window` (the ring is its child).
    explicit FocusRing(QWidget *window);

    // The widget the ring is drawn around (nothing: no focus in the window).
    QWidget *target() const { return target_; }

protected:
    bool eventFilter(QObject *watched, QEvent *event) override;
    void paintEvent(QPaintEvent *event) override;

private:
    void follow(QWidget *focused);
    void place();
    void watch(QWidget *widget, bool on);

    QPointer<QWidget> target_;
};

} // namespace ronny::widgets

#endif
