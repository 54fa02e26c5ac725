// What the station remembers between runs (QSettings): the last port that
// opened and its baud, the ports typed that opened (pseudo-terminals,
// /dev/rfcommN: no system list has them), the dialect of each port, the
// window layout for each screen size it ran on, and the last
// tuning values sent. Tests give it a
// settings file of their own so they never touch the user's.
#ifndef RONNY_STATION_STATION_SETTINGS_HPP
#define RONNY_STATION_STATION_SETTINGS_HPP

#include <QByteArray>
#include <QSettings>
#include <QSize>
#include <QString>
#include <QStringList>
#include <memory>
#include <optional>

#include "protocol/ronny_protocol.h"

#include "widgets/tuning_panel.hpp"

namespace ronny::station {

class StationSettings {
public:
    // The user's settings (organisation "ronny", application "ronny-station").
    StationSettings();
    // Settings kept in `settings` (e.g. an INI file in a temporary folder).
    explicit StationSettings(std::unique_ptr<QSettings> settings);

    // The last port that opened (one that failed is never the default).
    QString lastPort() const;
    void setLastPort(const QString &port);
    // Ports that opened, the latest first, at most kRecentPorts.
    static constexpr int kRecentPorts = 8;
    QStringList recentPorts() const;
    void addRecentPort(const QString &port);
    // The dialect last used on `port` (nothing: never chosen there).
    std::optional<ronny_dialect> dialectOf(const QString &port) const;
    void setDialectOf(const QString &port, ronny_dialect dialect);
    qint32 lastBaud() const;
    void setLastBaud(qint32 baud);

    // The layout last used on a screen whose free area has `screenSize`
    // (a laptop's and a desk monitor's layouts are kept apart); empty when
    // none was saved for that size.
    QByteArray windowGeometry(QSize screenSize) const;
    QByteArray windowState(QSize screenSize) const;
    void setWindowLayout(QSize screenSize, const QByteArray &geometry, const QByteArray &state);

    // Defaults: KP 3200, KD 4640, trim 0.
    widgets::TuningValues tuning() const;
    void setTuning(const widgets::TuningValues &values);

    // Whether a new link keeps the map of the previous session (default yes).
    bool keepMapOnNewLink() const;
    void setKeepMapOnNewLink(bool keep);

    void sync() { settings_->sync(); }

private:
    std::unique_ptr<QSettings> settings_;
};

} // namespace ronny::station

#endif
