#include "station/station_settings.hpp"

#include "session/command_frames.hpp"
#include "link/serial_link.hpp"
#include "protocol/ronny_message.hpp"

namespace ronny::station {

namespace {
const QString kPort = QStringLiteral("link/port");
const QString kBaud = QStringLiteral("link/baud");
const QString kRecentPortsKey = QStringLiteral("link/recentPorts");
// One map from port path to dialect name: a path's '/' never becomes a
// settings group.
const QString kDialects = QStringLiteral("link/dialects");
// "window-1280x696/geometry": one group per screen size.
QString layoutKey(QSize screenSize, const char *name)
{
    return QStringLiteral("window-%1x%2/%3").arg(screenSize.width()).arg(screenSize.height()).arg(QLatin1String(name));
}
const QString kKp = QStringLiteral("tuning/kp");
const QString kKd = QStringLiteral("tuning/kd");
const QString kTrim = QStringLiteral("tuning/trim");
const QString kKeepMap = QStringLiteral("map/keepOnNewLink");
} // namespace

StationSettings::StationSettings()
    : settings_(std::make_unique<QSettings>(QStringLiteral("ronny"), QStringLiteral("ronny-station")))
{
}

StationSettings::StationSettings(std::unique_ptr<QSettings> settings) : settings_(std::move(settings)) {}

QString StationSettings::lastPort() const { return settings_->value(kPort).toString(); }

void StationSettings::setLastPort(const QString &port) { settings_->setValue(kPort, port); }

QStringList StationSettings::recentPorts() const { return settings_->value(kRecentPortsKey).toStringList(); }

void StationSettings::addRecentPort(const QString &port)
{
    QStringList ports = recentPorts();
    ports.removeAll(port);
    ports.prepend(port);
    settings_->setValue(kRecentPortsKey, ports.mid(0, kRecentPorts));
}

std::optional<ronny_dialect> StationSettings::dialectOf(const QString &port) const
{
    return ronny::dialectNamed(settings_->value(kDialects).toMap().value(port).toString().toStdString());
}

void StationSettings::setDialectOf(const QString &port, ronny_dialect dialect)
{
    QVariantMap dialects = settings_->value(kDialects).toMap();
    dialects.insert(port, QString::fromLatin1(ronny::dialectName(dialect)));
    settings_->setValue(kDialects, dialects);
}

qint32 StationSettings::lastBaud() const
{
    bool ok = false;
    const int baud = settings_->value(kBaud, link::SerialLink::kDefaultBaud).toInt(&ok);
    return ok && baud > 0 ? baud : link::SerialLink::kDefaultBaud;
}

void StationSettings::setLastBaud(qint32 baud) { settings_->setValue(kBaud, baud); }

QByteArray StationSettings::windowGeometry(QSize screenSize) const
{
    return settings_->value(layoutKey(screenSize, "geometry")).toByteArray();
}

QByteArray StationSettings::windowState(QSize screenSize) const
{
    return settings_->value(layoutKey(screenSize, "state")).toByteArray();
}

void StationSettings::setWindowLayout(QSize screenSize, const QByteArray &geometry, const QByteArray &state)
{
    settings_->setValue(layoutKey(screenSize, "geometry"), geometry);
    settings_->setValue(layoutKey(screenSize, "state"), state);
}

widgets::TuningValues StationSettings::tuning() const
{
    return widgets::TuningValues{settings_->value(kKp, QString::number(session::kDefaultKp)).toString(),
                        settings_->value(kKd, QString::number(session::kDefaultKd)).toString(),
                        settings_->value(kTrim, QStringLiteral("0")).toString()};
}

void StationSettings::setTuning(const widgets::TuningValues &values)
{
    settings_->setValue(kKp, values.kp);
    settings_->setValue(kKd, values.kd);
    settings_->setValue(kTrim, values.trim);
}

bool StationSettings::keepMapOnNewLink() const { return settings_->value(kKeepMap, true).toBool(); }

void StationSettings::setKeepMapOnNewLink(bool keep) { settings_->setValue(kKeepMap, keep); }

} // namespace ronny::station
