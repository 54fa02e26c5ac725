// The face every source of robot bytes shows the station: a serial port, the
// in-process simulated robot, a recording being replayed. Models and widgets
// only ever see this, so they cannot tell the sources apart.
//
// A Link lives on the GUI thread; the work (port I/O, decoding) happens on a
// thread of its own (see ThreadedLink). Signals arrive on the GUI thread.
#ifndef RONNY_LINK_LINK_HPP
#define RONNY_LINK_LINK_HPP

#include <QByteArray>
#include <QList>
#include <QObject>
#include <QPair>
#include <QString>

#include "link/decoded_batch.hpp"
#include "link/link_state.hpp"

namespace ronny::link {

// How a session recording names a link: its kind ("serial", "simulator")
// and its settings in order. An empty kind means the link is not recorded
// (a replay is already a recording).
struct LinkDescription {
    QString kind;
    QList<QPair<QString, QString>> settings;
};

class Link : public QObject {
    Q_OBJECT
public:
    explicit Link(QObject *parent = nullptr);

    // What the user would call it: "/dev/rfcomm0 at 115200 baud".
    virtual QString name() const = 0;
    // Whether writes reach a robot (a replay, say, has no robot to drive).
    virtual bool acceptsCommands() const { return true; }
    // For the session file's header; not recorded by default.
    virtual LinkDescription description() const { return {}; }

    virtual void open() = 0;
    virtual void close() = 0;
    // Sends one encoded frame; dropped (and counted nowhere) when not open.
    virtual void write(const QByteArray &frame) = 0;

    LinkState state() const { return state_; }
    QString statusText() const { return statusText_; }

signals:
    // What crossed the link (both directions), decoded and timed.
    void batchDecoded(const ronny::link::DecodedBatch &batch);
    void bytesWritten(qint64 bytes);
    // `text` says in words what is happening ("Connection lost: ...").
    void stateChanged(ronny::link::LinkState state, const QString &text);

protected:
    // Subclasses report every state change through here.
    void setState(LinkState state, const QString &text);

private:
    LinkState state_ = LinkState::Closed;
    QString statusText_;
};

} // namespace ronny::link

#endif
