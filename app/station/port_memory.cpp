#include "station/port_memory.hpp"

#include "link/serial_link.hpp"

namespace ronny::station {

PortMemory::PortMemory(StationSettings &settings, session::Session &session, widgets::ConnectionBar &bar,
                       widgets::DialectNotice &notice, QObject *parent)
    : QObject(parent), settings_(settings), session_(session), bar_(bar)
{
    bar_.setRememberedPorts(settings_.recentPorts());
    connect(&bar_, &widgets::ConnectionBar::portTextChanged, this, &PortMemory::showRememberedDialect);
    connect(&session_, &session::Session::stateChanged, this,
            [this](link::LinkState state, const QString &) { rememberOpened(state); });
    connect(&session_.dialectCheck(), &model::DialectCheck::otherDialectLikely, &notice,
            &widgets::DialectNotice::showSuggestion);
    connect(&notice, &widgets::DialectNotice::switchRequested, this, &PortMemory::switchDialect);
    // A new link's bytes are its own: an old suggestion is void.
    connect(&session_, &session::Session::linkChanged, &notice, &QWidget::hide);
}

void PortMemory::rememberOpened(link::LinkState state)
{
    const auto *serial = qobject_cast<const link::SerialLink *>(session_.link());
    if (state != link::LinkState::Open || !serial) {
        return;
    }
    settings_.setLastPort(serial->portPath());
    settings_.setLastBaud(serial->baud());
    settings_.addRecentPort(serial->portPath());
    settings_.setDialectOf(serial->portPath(), serial->dialect());
    bar_.setRememberedPorts(settings_.recentPorts());
}

void PortMemory::showRememberedDialect(const QString &port)
{
    if (const std::optional<ronny_dialect> dialect = settings_.dialectOf(port)) {
        bar_.setDialect(*dialect);
    }
}

void PortMemory::switchDialect(ronny_dialect dialect)
{
    const auto *serial = qobject_cast<const link::SerialLink *>(session_.link());
    bar_.setDialect(dialect);
    session_.setDialect(dialect);
    if (serial) {
        session_.openSerial(serial->portPath(), serial->baud());
    }
}

} // namespace ronny::station
