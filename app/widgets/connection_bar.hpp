// Choosing the robot: a port from the system's list, one typed before that
// opened, or any typed path (pseudo-terminals and /dev/rfcommN are not in
// Qt's list), the baud rate, the dialect the robot speaks (standard, or the
// original 2015 robot's), the built-in simulated robot, Open and Close, and a
// status line in words. Two rows, to fit the top of the window's right
// column: the port with Open and Close, then the baud rate and dialect with
// the status (its first line, elided when it does not fit; its tooltip has
// all of it).
#ifndef RONNY_WIDGETS_CONNECTION_BAR_HPP
#define RONNY_WIDGETS_CONNECTION_BAR_HPP

#include <QComboBox>
#include <QLabel>
#include <QPushButton>
#include <QWidget>

#include "link/link_state.hpp"
#include "protocol/ronny_protocol.h"
#include "widgets/summary_label.hpp"

namespace ronny::widgets {

class ConnectionBar : public QWidget {
    Q_OBJECT
public:
    explicit ConnectionBar(QWidget *parent = nullptr);

    // The entry that stands for the in-process simulated robot.
    static QString simulatorEntry();

    // The system's ports (PortWatcher).
    void setPorts(const QStringList &ports);
    // Ports typed before that opened, listed after the system's.
    void setRememberedPorts(const QStringList &ports);
    void setPortText(const QString &text);
    void setBaud(qint32 baud);
    QString portText() const;
    // 0 when the baud field does not hold a positive whole number.
    qint32 baud() const;

    ronny_dialect dialect() const;
    void setDialect(ronny_dialect dialect);
    // The second row (baud rate, dialect and status): hidden while a replay
    // is open, where the Robot field says what is replayed and the baud rate
    // and dialect mean nothing.
    void setSecondRowShown(bool shown);

    void showState(link::LinkState state, const QString &text);
    // The whole status text (the bar shows its first line).
    QString statusText() const { return status_->fullText(); }

    SummaryLabel *statusLabel() const { return status_; }
    QComboBox *portBox() const { return port_; }
    QComboBox *dialectBox() const { return dialect_; }
    QPushButton *openButton() const { return open_; }
    QPushButton *closeButton() const { return close_; }

signals:
    void openRequested(const QString &port, qint32 baud);
    void closeRequested();
    // The port field holds another port (chosen or typed).
    void portTextChanged(const QString &port);

private:
    void requestOpen();
    void fillPortList();

    QComboBox *port_;
    QComboBox *baud_;
    QComboBox *dialect_;
    QStringList systemPorts_;
    QStringList rememberedPorts_;
    QPushButton *open_;
    QPushButton *close_;
    SummaryLabel *status_;
    QWidget *baudLabel_;
    QWidget *dialectLabel_;
};

} // namespace ronny::widgets

#endif
