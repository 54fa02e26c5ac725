// Always-on session recording: writes every byte a link receives and sends,
// with its direction and monotonic time, to a session file named by date and
// time (docs/recording-format.md).
//
// The recorder listens to the link worker's raw-traffic signals with a direct
// connection, so it writes on the link thread, as chunks arrive, through
// ronny_recording's Writer. Chunks are merged into records of up to 20 ms or
// 4 KB (CoalescingWriter), written within 20 ms by a timer on the link
// thread: a crash or kill -9 loses at most the last 20 ms. The file is
// created with the first chunk, so a port that never delivers leaves no file.
//
// When the file cannot be made or written (a full disk, a read-only or
// missing folder) recordingFailed() says why, once for a kind of failure
// (the retries failing alike say nothing new); the recorder tries again every
// kRetryIntervalUs with the chunks that keep coming, and recordingStarted()
// tells when it works again. The file it resumes in continues the session's
// numbering ("2026-05-17_09-30-00-2.ronnyrec" after "...-00.ronnyrec").
// On a full disk the file being written keeps every whole record written
// before the failure, and a retry that cannot even write a header leaves no
// file (recording::Writer removes it). A session longer than the
// session limit continues in a new file; after each new file the folder is
// trimmed to its limit, the oldest sessions first.
#ifndef RONNY_LINK_SESSION_RECORDER_HPP
#define RONNY_LINK_SESSION_RECORDER_HPP

#include <QObject>
#include <QString>
#include <QTimer>
#include <memory>

#include "link/link.hpp"
#include "link/link_worker.hpp"
#include "recording/coalescing_writer.hpp"
#include "recording/writer.hpp"

namespace ronny::link {

// The limits of what recording keeps on disk (configurable, --max-session-mb
// and --max-folder-mb of ronny-station).
struct RecordingLimits {
    qint64 sessionBytes = 256ll << 20; // then the session continues in a new file
    qint64 folderBytes = 4ll << 30;    // then the oldest sessions are removed
};

class SessionRecorder : public QObject {
    Q_OBJECT
public:
    static constexpr const char *kFileSuffix = ".ronnyrec";

    // `directory` is created when needed; `appVersion` goes into the header.
    static constexpr qint64 kRetryIntervalUs = 2000000;

    SessionRecorder(QString directory, const LinkDescription &link, QString appVersion,
                    RecordingLimits limits = {});
    ~SessionRecorder() override;

    // Starts listening to the worker (before its link opens). The recorder
    // must outlive the worker's thread.
    void observe(LinkWorker *worker);

signals:
    // Emitted from the link thread; queued to receivers on the GUI thread.
    void recordingStarted(const QString &path);
    void recordingFailed(const QString &reason);

private:
    // Link thread only.
    void record(recording::Direction direction, const QByteArray &bytes, qint64 monotonicUs);
    bool createFile();
    // `code` is the errno when there is one: failures of one code are told once.
    void fail(const QString &reason, int code);
    void flushPending();
    void closeFile();

    QString directory_;
    recording::SessionHeader header_;
    RecordingLimits limits_;
    std::unique_ptr<recording::Writer> writer_;
    std::unique_ptr<recording::CoalescingWriter> coalescer_;
    std::unique_ptr<QTimer> flushTimer_; // lives on the link thread
    bool failed_ = false;
    qint64 lastAttemptUs_ = 0;
    QString lastReason_; // the failure last reported (a retry failing alike says nothing new)
    int lastCode_ = 0;
    // The name the session's files are numbered under: kept across failures,
    // new for each session (and for each continuation past the session limit).
    QString sessionBase_;
};

// A new session file's name for the local time now: "2026-05-17_09-30-00".
QString sessionBaseName();

} // namespace ronny::link

#endif
