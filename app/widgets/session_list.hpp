// The recorded sessions in the session folder, newest first, then the
// sample recordings that ship with the station: start time, length, size,
// link kind, port or maze, damage and file. A session can be replayed
// (double-click or Replay) or deleted; the session being recorded now and
// the samples cannot be deleted. The session being recorded shows its length
// and size as they grow. Folders and files are read on a thread of their
// own, and of each file only its header and its end
// (recording::readSessionSummary), so a folder of long or damaged files never
// holds up the window.
#ifndef RONNY_WIDGETS_SESSION_LIST_HPP
#define RONNY_WIDGETS_SESSION_LIST_HPP

#include <QLabel>
#include <QPushButton>
#include <QTableWidget>
#include <QTimer>
#include <QWidget>
#include <optional>

#include "recording/session_header.hpp"

namespace ronny::widgets {

struct SessionInfo {
    QString path;
    QString started; // local date and time of the header's start_time ("" when unreadable)
    double durationSeconds = 0;
    qint64 sizeBytes = 0;
    QString problem; // why the file is not readable or what damage it has
    std::optional<recording::SessionHeader> header; // link kind and settings, when readable
    bool sample = false; // a sample recording that ships with the station

    // "serial", "simulator" ("" when unreadable).
    QString linkKind() const;
    // The serial port or the simulator's maze ("" when the header names none).
    QString portOrMaze() const;
};

// Reads one session file (any thread).
SessionInfo readSession(const QString &path);
// Reads the sessions of a folder, newest first (any thread).
QList<SessionInfo> listSessions(const QString &directory);

class SessionList : public QWidget {
    Q_OBJECT
public:
    explicit SessionList(QWidget *parent = nullptr);

    // How often the session being recorded is read again.
    static constexpr int kLiveIntervalMs = 1000;
    enum Column { Started, Length, Size, LinkKind, PortOrMaze, Damage, File, ColumnCount };

    void setDirectory(const QString &directory);
    // Where the sample recordings are (listed after the sessions).
    void setSampleDirectory(const QString &directory);
    // The file being written now: listed, not deletable, read again every
    // kLiveIntervalMs.
    void setCurrentRecording(const QString &path);
    // Reads the folder again, off the GUI thread; refreshed() follows.
    void refresh();
    // Deletes a listed session; false (and the reason shown) when it is the
    // current recording or cannot be removed.
    bool deleteSession(const QString &path);

    QTableWidget *table() const { return table_; }
    QLabel *messageLabel() const { return message_; }
    const QList<SessionInfo> &sessions() const { return sessions_; }

signals:
    void replayRequested(const QString &path);
    // sessions() and the table show the folder as read by the last refresh().
    void refreshed();
    // The current recording's row shows its file as read just now.
    void currentRecordingRead();

private:
    QString selectedPath() const;
    void show(QList<SessionInfo> sessions);
    void fillTable();
    // Reads the current recording again, off the GUI thread.
    void readCurrent();
    void showCurrent(const SessionInfo &info);

    QString directory_;
    QString sampleDirectory_;
    QString current_;
    QTimer liveTimer_;
    bool currentReadPending_ = false;
    QList<SessionInfo> sessions_;
    quint64 generation_ = 0; // of the newest refresh; older results are dropped
    QTableWidget *table_;
    QPushButton *replay_;
    QPushButton *delete_;
    QPushButton *refresh_;
    QLabel *message_;
};

} // namespace ronny::widgets

#endif
