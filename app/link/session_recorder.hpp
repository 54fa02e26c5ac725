// Always-on session recording: writes every byte a link receives and sends,
// with its direction and monotonic time, to a session file named by date and
// time (docs/recording-format.md).
//
// The recorder listens to the link worker's raw-traffic signals with a direct
// connection, so it writes on the link thread, as each chunk arrives, through
// ronny_recording's Writer (one write(2) per record): a crash or kill -9 of
// the station loses nothing that was received before it. The file is created
// with the first chunk, so a port that never delivers leaves no empty file.
#ifndef RONNY_LINK_SESSION_RECORDER_HPP
#define RONNY_LINK_SESSION_RECORDER_HPP

#include <QObject>
#include <QString>
#include <memory>

#include "link/link.hpp"
#include "link/link_worker.hpp"
#include "recording/writer.hpp"

namespace ronny::link {

class SessionRecorder : public QObject {
    Q_OBJECT
public:
    static constexpr const char *kFileSuffix = ".ronnyrec";

    // `directory` is created when needed; `appVersion` goes into the header.
    SessionRecorder(QString directory, const LinkDescription &link, QString appVersion);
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

    QString directory_;
    recording::SessionHeader header_;
    std::unique_ptr<recording::Writer> writer_;
    bool failed_ = false;
};

// A new session file's name for the local time now: "2026-05-17_09-30-00".
QString sessionBaseName();

} // namespace ronny::link

#endif
