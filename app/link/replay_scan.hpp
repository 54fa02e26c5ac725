// The one read of a whole recording a replay needs before it can play (its
// length, damage and marks: ReplayTimeline::scan), on a thread of its own:
// a recording of hundreds of MB takes seconds to read, and the window must
// answer meanwhile. The scan owns the replay's cursor while it runs and
// gives it back, at the start, when it ends. Destroying a scan that still
// runs stops it at its next event and waits for it (milliseconds), so
// nothing it found reaches anyone afterwards.
#ifndef RONNY_LINK_REPLAY_SCAN_HPP
#define RONNY_LINK_REPLAY_SCAN_HPP

#include <QObject>
#include <QThread>
#include <QTimer>
#include <memory>

#include "link/replay_cursor.hpp"
#include "link/replay_timeline.hpp"

namespace ronny::link {

class ReplayScan : public QObject {
    Q_OBJECT
public:
    // How often progress() is emitted while the scan runs.
    static constexpr int kProgressIntervalMs = 100;

    // Starts reading the recording through `cursor` at once.
    explicit ReplayScan(std::unique_ptr<ReplayCursor> cursor, QObject *parent = nullptr);
    ~ReplayScan() override;
    ReplayScan(const ReplayScan &) = delete;
    ReplayScan &operator=(const ReplayScan &) = delete;

    bool isFinished() const { return finished_; }
    // How much of the file was read: 0 to 100.
    int percent() const;
    // After finished(): the cursor, back at the start, and what was found.
    std::unique_ptr<ReplayCursor> takeCursor() { return std::move(cursor_); }
    ReplayTimeline takeTimeline() { return std::move(timeline_); }

signals:
    void progress(int percent);
    // The whole file was read (on the thread that made the scan).
    void finished();

private:
    void onThreadFinished();

    std::unique_ptr<ReplayCursor> cursor_;
    uint64_t fileSize_;
    ScanControl control_;
    ReplayTimeline timeline_;
    std::unique_ptr<QThread> thread_;
    QTimer progressTimer_;
    int lastPercent_ = -1;
    bool finished_ = false;
};

} // namespace ronny::link

#endif
