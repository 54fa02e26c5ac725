#include "model/link_health.hpp"

#include <QLocale>

namespace ronny::model {

const char *healthName(Health health)
{
    switch (health) {
    case Health::NoLink: return QT_TRANSLATE_NOOP("LinkHealth", "no link");
    case Health::Live: return QT_TRANSLATE_NOOP("LinkHealth", "live");
    case Health::Quiet: return QT_TRANSLATE_NOOP("LinkHealth", "quiet");
    case Health::Lost: return QT_TRANSLATE_NOOP("LinkHealth", "lost");
    }
    return "?";
}

LinkHealth::LinkHealth(QObject *parent) : QObject(parent) {}

std::optional<qint64> LinkHealth::ageMs() const
{
    if (!lastByteMs_) {
        return std::nullopt;
    }
    return std::max<qint64>(0, nowMs_ - *lastByteMs_);
}

QString LinkHealth::ageText() const
{
    const std::optional<qint64> age = ageMs();
    if (!age) {
        return {};
    }
    if (*age < 10000) {
        return tr("%1 s").arg(QLocale().toString(static_cast<double>(*age) / 1000.0, 'f', 1));
    }
    if (*age < 120000) {
        return tr("%1 s").arg(*age / 1000);
    }
    return tr("%1 min").arg(*age / 60000);
}

void LinkHealth::linkOpened(qint64 nowMs)
{
    nowMs_ = nowMs;
    openedMs_ = nowMs;
    lastByteMs_.reset();
    outages_ = 0;
    setHealth(Health::Live);
    emit changed();
}

void LinkHealth::bytesArrived(qint64 nowMs)
{
    nowMs_ = std::max(nowMs_, nowMs);
    lastByteMs_ = nowMs;
    if (health_ == Health::Quiet) {
        setHealth(Health::Live);
        emit changed();
    }
}

void LinkHealth::linkLost(qint64 nowMs)
{
    nowMs_ = std::max(nowMs_, nowMs);
    if (health_ != Health::Lost) {
        ++outages_;
    }
    setHealth(Health::Lost);
    emit changed();
}

void LinkHealth::linkReturned(qint64 nowMs)
{
    nowMs_ = std::max(nowMs_, nowMs);
    openedMs_ = nowMs_;
    // Quiet, not live: what is on screen is still old until a byte comes.
    setHealth(Health::Quiet);
    emit changed();
}

void LinkHealth::linkClosed()
{
    lastByteMs_.reset();
    setHealth(Health::NoLink);
    emit changed();
}

void LinkHealth::tick(qint64 nowMs)
{
    if (health_ == Health::NoLink) {
        return;
    }
    nowMs_ = std::max(nowMs_, nowMs);
    if (health_ == Health::Live) {
        const qint64 since = lastByteMs_ ? *lastByteMs_ : openedMs_;
        if (nowMs_ - since > kQuietAfterMs) {
            setHealth(Health::Quiet);
        }
    }
    emit changed();
}

void LinkHealth::setHealth(Health health)
{
    if (health == health_) {
        return;
    }
    health_ = health;
    emit healthChanged(health);
}

} // namespace ronny::model
