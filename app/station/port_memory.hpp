// What the station remembers of each serial port (StationSettings) and
// does with it: a port that opened becomes the default of the next start
// and joins the port list (a port that failed does neither), the dialect
// used on it is chosen again with it, and when the robot's bytes read as
// the other dialect (model::DialectCheck) the notice offers to switch,
// which reopens the port in that dialect.
#ifndef RONNY_STATION_PORT_MEMORY_HPP
#define RONNY_STATION_PORT_MEMORY_HPP

#include <QObject>

#include "session/session.hpp"
#include "station/station_settings.hpp"
#include "widgets/connection_bar.hpp"
#include "widgets/dialect_notice.hpp"

namespace ronny::station {

class PortMemory : public QObject {
    Q_OBJECT
public:
    PortMemory(StationSettings &settings, session::Session &session, widgets::ConnectionBar &bar,
               widgets::DialectNotice &notice, QObject *parent = nullptr);

private:
    void rememberOpened(link::LinkState state);
    void showRememberedDialect(const QString &port);
    void switchDialect(ronny_dialect dialect);

    StationSettings &settings_;
    session::Session &session_;
    widgets::ConnectionBar &bar_;
};

} // namespace ronny::station

#endif
