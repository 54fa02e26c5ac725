// The on-screen driving pad: buttons that act like the keys while pressed,
// a big Stop, and a line that says whether the keys drive now (the pad or
// the map has the focus), what teleop is doing, or why it is disabled. The
// pad itself takes the keyboard focus (one Tab stop): focused, it arms the
// drive keys.
//
// Where the drive buttons can do nothing (the robot reports autonomous
// mode, a replay is shown) the window collapses the pad to a compact strip
// (Stop beside the line saying why) and gives its room to the other panels;
// it comes back whole in manual mode.
#ifndef RONNY_WIDGETS_TELEOP_PAD_HPP
#define RONNY_WIDGETS_TELEOP_PAD_HPP

#include <QFrame>
#include <QGridLayout>
#include <QLabel>
#include <QMap>
#include <QPushButton>

#include "widgets/elided_label.hpp"

#include "widgets/teleop_controller.hpp"

namespace ronny::widgets {

class TeleopPad : public QFrame {
    Q_OBJECT
public:
    explicit TeleopPad(TeleopController &controller, QWidget *parent = nullptr);

    QPushButton *button(session::DriveCommand command) const { return buttons_.value(command); }
    QPushButton *stopButton() const { return stop_; }
    QString statusText() const { return status_->text(); }

    void setCompact(bool compact);
    bool isCompact() const { return compact_; }

signals:
    void compactChanged(bool compact);

protected:
    void paintEvent(QPaintEvent *event) override;
    void focusInEvent(QFocusEvent *event) override;
    void focusOutEvent(QFocusEvent *event) override;

private:
    QPushButton *makeButton(session::DriveCommand command, const QString &text);
    void arrange();
    void refresh();
    QString statusLine() const;

    TeleopController &controller_;
    QMap<session::DriveCommand, QPushButton *> buttons_;
    QPushButton *stop_;
    QLabel *status_;
    ElidedLabel *stripStatus_; // the status in the strip
    QGridLayout *grid_;
    bool compact_ = false;
};

} // namespace ronny::widgets

#endif
