// Whether what the station shows is current: the health of the link and the
// age of the last byte from the robot. The robot sends sensor data at 5 Hz,
// so more than half a second without a byte is news (quiet), and a port
// that failed is lost until it comes back.
//
// It keeps no clock of its own: the session reports bytes and link states
// with the time they happened, and calls tick() with the time now.
#ifndef RONNY_MODEL_LINK_HEALTH_HPP
#define RONNY_MODEL_LINK_HEALTH_HPP

#include <QObject>
#include <QString>
#include <optional>

namespace ronny::model {

enum class Health {
    NoLink, // nothing attached, or a replay (which has no live robot)
    Live,   // a byte arrived within the last kQuietAfterMs
    Quiet,  // open, but nothing arrived for longer than that
    Lost    // the port failed or vanished; the station reconnects
};

// "no link", "live", "quiet", "lost"
const char *healthName(Health health);

class LinkHealth : public QObject {
    Q_OBJECT
public:
    static constexpr qint64 kQuietAfterMs = 500;

    explicit LinkHealth(QObject *parent = nullptr);

    Health health() const { return health_; }
    // Whether values on screen are current (drawn normally).
    bool isCurrent() const { return health_ == Health::Live || health_ == Health::NoLink; }
    // Milliseconds since the last byte, as of the last call; empty before
    // the first byte of the link.
    std::optional<qint64> ageMs() const;
    // "0.3 s", "12 s", "4 min"; empty before the first byte.
    QString ageText() const;
    // How many times the link was lost since it was opened.
    int outages() const { return outages_; }

    // A live link was opened (counts as live until kQuietAfterMs pass).
    void linkOpened(qint64 nowMs);
    void bytesArrived(qint64 nowMs);
    void linkLost(qint64 nowMs);
    // The link came back after a loss (same session).
    void linkReturned(qint64 nowMs);
    void linkClosed();
    // Advances the clock: live turns quiet after kQuietAfterMs of silence.
    void tick(qint64 nowMs);

signals:
    // Health changed (a banner, the stale drawing).
    void healthChanged(ronny::model::Health health);
    // Health or age changed: once per tick while a link is attached.
    void changed();

private:
    void setHealth(Health health);

    Health health_ = Health::NoLink;
    std::optional<qint64> lastByteMs_;
    qint64 nowMs_ = 0;
    qint64 openedMs_ = 0;
    int outages_ = 0;
};

} // namespace ronny::model

Q_DECLARE_METATYPE(ronny::model::Health)

#endif
