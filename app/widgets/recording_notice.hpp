// A notice in the window while the session is not being recorded although
// recording is on: why (the system's reason), what to do, and that the
// station goes on trying by itself. It hides when recording works again.
// (The status bar's message is easily missed or covered: this is not.)
#ifndef RONNY_WIDGETS_RECORDING_NOTICE_HPP
#define RONNY_WIDGETS_RECORDING_NOTICE_HPP

#include <QFrame>
#include <QLabel>

#include "session/session.hpp"

namespace ronny::widgets {

class RecordingNotice : public QFrame {
    Q_OBJECT
public:
    // Follows the session's recording.
    explicit RecordingNotice(const session::Session &session, QWidget *parent = nullptr);

    void showFailure(const QString &reason);
    QString text() const { return text_->text(); }

private:
    QLabel *text_;
};

} // namespace ronny::widgets

#endif
