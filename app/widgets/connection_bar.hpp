// Choosing the robot: a port from the system's list or any typed path
// (pseudo-terminals and /dev/rfcommN are not in Qt's list), the baud rate,
// the built-in simulated robot, Open and Close, and a status line in words.
// Two rows, to fit the top of the window's right column: the port with Open
// and Close, then the baud rate with the status (elided when it does not
// fit; its tooltip has all of it).
#ifndef RONNY_WIDGETS_CONNECTION_BAR_HPP
#define RONNY_WIDGETS_CONNECTION_BAR_HPP

#include <QComboBox>
#include <QLabel>
#include <QPushButton>
#include <QWidget>

#include "link/link_state.hpp"
#include "widgets/elided_label.hpp"

namespace ronny::widgets {

class ConnectionBar : public QWidget {
    Q_OBJECT
public:
    explicit ConnectionBar(QWidget *parent = nullptr);

    // The entry that stands for the in-process simulated robot.
    static QString simulatorEntry();

    void setPorts(const QStringList &ports);
    void setPortText(const QString &text);
    void setBaud(qint32 baud);
    QString portText() const;
    // 0 when the baud field does not hold a positive whole number.
    qint32 baud() const;

    void showState(link::LinkState state, const QString &text);
    // The second row (baud rate and status): hidden while a replay is open,
    // where the Robot field says what is replayed and the baud rate means
    // nothing.
    void setSecondRowShown(bool shown);
    QString statusText() const { return status_->text(); }

    QComboBox *portBox() const { return port_; }
    QPushButton *openButton() const { return open_; }
    QPushButton *closeButton() const { return close_; }

signals:
    void openRequested(const QString &port, qint32 baud);
    void closeRequested();

private:
    void requestOpen();

    QComboBox *port_;
    QComboBox *baud_;
    QPushButton *open_;
    QPushButton *close_;
    ElidedLabel *status_;
    QWidget *baudLabel_;
};

} // namespace ronny::widgets

#endif
