// A Link that plays a session recording instead of a robot: the recorded
// messages of both directions reach the station exactly as they did live
// (the same protocol decoder, the same batches of timed events), at the
// recorded times divided by the speed. Nothing is sent anywhere: teleop and
// tuning are off.
//
// Seeking backwards emits rewound() (the models clear themselves) and then one
// batch with every message up to the new position; forwards it only sends
// the messages in between. All decoding happened when the file was loaded.
#ifndef RONNY_LINK_REPLAY_LINK_HPP
#define RONNY_LINK_REPLAY_LINK_HPP

#include <QElapsedTimer>
#include <QTimer>

#include "link/link.hpp"
#include "link/replay_timeline.hpp"

namespace ronny::link {

class ReplayLink : public Link {
    Q_OBJECT
public:
    static constexpr double kMinSpeed = 0.25;
    static constexpr double kMaxSpeed = 64.0;

    ReplayLink(ReplayTimeline timeline, QString path, QObject *parent = nullptr);

    QString name() const override;
    bool acceptsCommands() const override { return false; }
    // Opens paused at the start; play() starts it.
    void open() override;
    void close() override;
    void write(const QByteArray &frame) override;

    const ReplayTimeline &timeline() const { return timeline_; }
    QString path() const { return path_; }
    uint64_t positionUs() const { return positionUs_; }
    uint64_t durationUs() const { return timeline_.durationUs(); }
    // Events (of both directions) replayed so far.
    std::size_t eventsReplayed() const { return cursor_; }
    bool isPlaying() const { return playing_; }
    double speed() const { return speed_; }

    void play();
    void pause();
    // Clamped to kMinSpeed..kMaxSpeed.
    void setSpeed(double speed);
    // Shows the state at timeUs (clamped to the session).
    void seek(uint64_t timeUs);
    // Replays up to and including the next received message, then pauses.
    void stepToNextMessage();
    void jumpToStart() { seek(0); }
    void jumpToEnd() { seek(durationUs()); }

signals:
    // The models must forget everything: a batch with the new state follows.
    void rewound();
    void positionChanged(quint64 timeUs);
    void playingChanged(bool playing);

private:
    void tick();
    // Delivers events [cursor_, end) and moves the cursor there.
    void deliverUpTo(std::size_t end);
    void setPosition(uint64_t timeUs);

    ReplayTimeline timeline_;
    QString path_;
    QTimer timer_;
    QElapsedTimer sinceTick_;
    std::size_t cursor_ = 0;
    uint64_t positionUs_ = 0;
    bool playing_ = false;
    double speed_ = 1.0;
};

} // namespace ronny::link

#endif
