// The recorded sessions in the session folder, newest first, then anything
// else found there (listed as what it is not), then the sample recordings
// that ship with the station: start, length, size, link, result, note,
// damage and file, the columns fitted to the list's width (fitted_columns.hpp).
//
// The rows belong to files, not to positions (session_table_model.hpp): a
// new recording appearing at the top, a file vanishing or a sample folder
// read late never moves the selection off the recording it is on, so
// Replay and Delete act on the recording the user picked.
//
// Delete moves the selected recordings and their side files to the
// desktop's trash, and Undo (or Ctrl+Z) puts them back while the window is
// open; where there is no trash it asks first, naming each file with its
// date and length, and then deletes for good. The recording being written
// and the samples are never deleted.
//
// A note is written in the list (double-click or F2 on its cell) and kept
// beside the recording (session_note.hpp). The result column is read from
// each whole file in the background, one file at a time (session_result.hpp). Folders and files are read on a
// thread of their own, each file's header, end and note only; the session
// being recorded shows its length and size as they grow.
#ifndef RONNY_WIDGETS_SESSION_LIST_HPP
#define RONNY_WIDGETS_SESSION_LIST_HPP

#include <QLabel>
#include <QMessageBox>
#include <QPointer>
#include <QPushButton>
#include <QTableView>
#include <QTimer>
#include <QWidget>
#include <vector>

#include "widgets/session_info.hpp"
#include "widgets/session_result.hpp"
#include "widgets/session_table_model.hpp"
#include "widgets/session_trash.hpp"

namespace ronny::widgets {

class FittedColumns;

class SessionList : public QWidget {
    Q_OBJECT
public:
    explicit SessionList(QWidget *parent = nullptr);

    // How often the session being recorded is read again.
    static constexpr int kLiveIntervalMs = 1000;
    using Column = SessionTableModel::Column;

    void setDirectory(const QString &directory);
    // Where the sample recordings are (listed after the sessions).
    void setSampleDirectory(const QString &directory);
    // The file being written now: listed, not deletable, read again every
    // kLiveIntervalMs.
    void setCurrentRecording(const QString &path);
    // Reads the folder again, off the GUI thread; refreshed() follows.
    void refresh();

    // The files of the selected rows, top to bottom.
    QStringList selectedPaths() const;
    // Selects the rows of these files (the first one current).
    void selectPaths(const QStringList &paths);
    // Delete: the selected sessions to the trash (or, with no trash, after
    // the confirmation). Nothing is deleted when one of them is the current
    // recording or a sample; the message says why.
    void deleteSelected();
    // The same for one listed file; false when it is refused or could not go.
    bool deleteSession(const QString &path);
    // Puts the last deleted sessions back from the trash.
    bool undoDelete();
    bool canUndo() const { return !undo_.empty(); }
    // The question asked before deleting for good, while it is open.
    QMessageBox *pendingConfirmation() const { return confirmation_; }

    QTableView *table() const { return table_; }
    SessionTableModel *model() const { return model_; }
    QLabel *messageLabel() const { return message_; }
    QPushButton *replayButton() const { return replay_; }
    QPushButton *deleteButton() const { return delete_; }
    QPushButton *undoButton() const { return undoButton_; }
    QPushButton *compareButton() const { return compare_; }
    const QList<SessionInfo> &sessions() const { return model_->sessions(); }
    // A cell's whole text.
    QString cellText(int row, Column column) const { return model_->text(row, column); }

signals:
    void replayRequested(const QString &path);
    // Runs side by side: the selected sessions (two or more).
    void compareRequested(const QStringList &paths);
    // sessions() and the table show the folder as read by the last refresh().
    void refreshed();
    // The current recording's row shows its file as read just now.
    void currentRecordingRead();

private:
    void buildLayout();
    void connectControls();
    void updateButtons();
    void showSessions(QList<SessionInfo> sessions);
    // Reads the current recording again, off the GUI thread.
    void readCurrent();
    void showCurrent(const SessionInfo &info);
    void storeNote(const QString &path, const QString &note);
    // Why these files cannot be deleted; empty when they can.
    QString deletionRefusal(const QStringList &paths) const;
    void trash(const QStringList &paths);
    void askToDeleteForGood(const QStringList &paths);
    void deleteForGood(const QStringList &paths);
    QString describeForConfirmation(const QString &path) const;

    QString directory_;
    QString sampleDirectory_;
    QString current_;
    QTimer liveTimer_;
    bool currentReadPending_ = false;
    quint64 generation_ = 0; // of the newest refresh; older results are dropped
    SessionTableModel *model_;
    SessionResults results_;
    QTableView *table_;
    FittedColumns *columns_;
    QPushButton *replay_;
    QPushButton *compare_;
    QPushButton *delete_;
    QPushButton *undoButton_;
    QPushButton *refresh_;
    QLabel *message_;
    QPointer<QMessageBox> confirmation_;
    // Each Delete's sessions, the last one last.
    std::vector<QList<TrashedRecording>> undo_;
    QStringList selectWhenListed_; // put back by Undo: selected once the folder is read
};

} // namespace ronny::widgets

#endif
