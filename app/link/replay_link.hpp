// A Link that plays a session recording instead of a robot: the recorded
// messages of both directions reach the station exactly as they did live
// (the same protocol decoder, the same batches of timed events), at the
// recorded times divided by the speed. Nothing is sent anywhere: teleop and
// tuning are off.
//
// The file is read as the replay moves (ReplayCursor), never held whole:
// memory is the same for a minute or a day. It is read through once first,
// on a thread of its own (ReplayScan), for its length, damage and marks:
// until scanned() the replay holds still (play and seek do nothing) and
// reports how far the scan is (scanProgress). Seeking forwards sends the
// messages in between; backwards it emits rewound() (the models clear
// themselves) and reads again from the start up to the new position, since
// the map and the robot's state build on every message before. Messages go
// out in batches of at most kMaxBatchEvents.
//
// A seek over much of a big recording is millions of messages for the
// models (seconds of work for an hour at the full link rate), so it is done
// in slices of kSeekSliceMs between which the event loop runs: the window
// keeps answering, shows the models filling and the seek's progress
// (seekProgress), and a new seek, Close or play meanwhile take effect at
// once. A seek over a few batches ends inside seek().
#ifndef RONNY_LINK_REPLAY_LINK_HPP
#define RONNY_LINK_REPLAY_LINK_HPP

#include <QElapsedTimer>
#include <QTimer>
#include <algorithm>
#include <memory>
#include <optional>

#include "link/link.hpp"
#include "link/replay_cursor.hpp"
#include "link/replay_scan.hpp"
#include "link/replay_timeline.hpp"

namespace ronny::link {

class ReplayLink : public Link {
    Q_OBJECT
public:
    static constexpr double kMinSpeed = 0.25;
    static constexpr double kMaxSpeed = 64.0;

    static constexpr std::size_t kMaxBatchEvents = 2048;
    // The work a seek does before the event loop runs again: well under a
    // frame at 60 Hz with the repaint it causes.
    static constexpr int kSeekSliceMs = 10;

    // Opens a recording (its header is read at once) and starts reading it
    // through on a thread; nothing (and the reason in `error`) when it
    // cannot be replayed.
    static std::unique_ptr<ReplayLink> create(const QString &path, QString *error);
    ReplayLink(std::unique_ptr<ReplayCursor> cursor, QString path, QObject *parent = nullptr);

    QString name() const override;
    // What is replayed, for the window's Robot field: "replay of FILE,
    // started 2026-01-02 10:00:00" (the session's local start time).
    QString whatIsReplayed() const;
    bool acceptsCommands() const override { return false; }
    // Opens paused at the start; play() starts it.
    void open() override;
    void close() override;
    void write(const QByteArray &frame) override;

    const recording::SessionHeader &header() const { return header_; }
    // The recording was read through: timeline() is known, the replay can move.
    bool isScanned() const { return cursor_ != nullptr; }
    // How much of the recording the scan has read, 0 to 100.
    int scanPercent() const { return isScanned() ? 100 : scan_->percent(); }
    // Empty until scanned().
    const ReplayTimeline &timeline() const { return timeline_; }
    QString path() const { return path_; }
    uint64_t positionUs() const { return positionUs_; }
    uint64_t durationUs() const { return timeline_.durationUs(); }
    // Events (of both directions) replayed so far.
    std::size_t eventsReplayed() const { return cursor_ ? cursor_->eventsTaken() : 0; }
    // Decoded events held, not yet replayed (a bounded number).
    std::size_t eventsHeld() const { return cursor_ ? cursor_->eventsHeld() : 0; }
    bool isPlaying() const { return playing_; }
    double speed() const { return speed_; }

    void play();
    void pause();
    // Clamped to kMinSpeed..kMaxSpeed.
    void setSpeed(double speed);
    // Shows the state at timeUs (clamped to the session): positionUs() is
    // timeUs at once, the models get there slice by slice (isSeeking()).
    void seek(uint64_t timeUs);
    // The work of one slice of a seek (kSeekSliceMs unless set): tests
    // shorten it so that a seek of a given size takes many slices on any
    // machine.
    void setSeekSliceMs(int ms) { seekSliceMs_ = std::max(1, ms); }
    // A seek has not yet delivered every message up to its position.
    bool isSeeking() const { return seekTargetUs_.has_value(); }
    // Ends the seek now, without returning to the event loop: for callers
    // that need the state at once (benchmarks, tests of the result).
    void finishSeek();
    // Replays up to and including the next received message, then pauses
    // (nothing while a seek is under way).
    void stepToNextMessage();
    void jumpToStart() { seek(0); }
    void jumpToEnd() { seek(durationUs()); }

signals:
    void scanProgress(int percent);
    // The recording was read through: its length, damage and marks are known.
    void scanned();
    // The models must forget everything: a batch with the new state follows.
    void rewound();
    void positionChanged(quint64 timeUs);
    void playingChanged(bool playing);
    // A seek's progress, 0 to 99, after each slice that did not end it.
    void seekProgress(int percent);
    // The models show positionUs(): the seek is over.
    void seekFinished();

private:
    enum class Delivery {
        Stopped,  // `more` said no to the next event
        Ended,    // the recording ended first
        OutOfTime // `mayGoOn` said no after a batch
    };

    void takeScan();
    void tick();
    // Delivers the events up to and including timeUs.
    void deliverUpTo(uint64_t timeUs);
    // Delivers events while `more` says so of the next one, asking
    // `mayGoOn` after each full batch.
    template <typename More, typename MayGoOn> Delivery deliverWhile(More more, MayGoOn mayGoOn);
    template <typename More> Delivery deliverWhile(More more)
    {
        return deliverWhile(more, [] { return true; });
    }
    // One slice of the seek under way (all of it with no limit), then the
    // next one is scheduled or the seek ends.
    void continueSeek(bool withoutLimit = false);
    int seekPercent() const;
    void setPosition(uint64_t timeUs);

    recording::SessionHeader header_;
    ReplayTimeline timeline_;
    QString path_;
    QTimer timer_;
    QElapsedTimer sinceTick_;
    // Fires (at once, once) for the next slice of a seek.
    QTimer seekSliceTimer_;
    // Where the seek under way goes, and where its delivering began.
    std::optional<uint64_t> seekTargetUs_;
    uint64_t seekFromUs_ = 0;
    int seekSliceMs_ = kSeekSliceMs;
    // The scan has the cursor until it ends; then the replay has it.
    std::unique_ptr<ReplayScan> scan_;
    std::unique_ptr<ReplayCursor> cursor_;
    // Session time of the last event delivered (none since the start).
    std::optional<uint64_t> deliveredUs_;
    uint64_t positionUs_ = 0;
    bool playing_ = false;
    double speed_ = 1.0;
};

} // namespace ronny::link

#endif
