#include "widgets/recording_notice.hpp"

#include <QDir>
#include <QHBoxLayout>

#include "widgets/palette_colours.hpp"
#include "widgets/sentence.hpp"

namespace ronny::widgets {

RecordingNotice::RecordingNotice(const session::Session &session, QWidget *parent)
    : QFrame(parent), text_(new QLabel(this))
{
    setObjectName(QStringLiteral("recordingNotice"));
    setFrameShape(QFrame::StyledPanel);
    applyNoticeColours(*this, problemNoticeColours(parent ? parent->palette() : palette()));
    text_->setWordWrap(true);
    text_->setTextInteractionFlags(Qt::TextSelectableByMouse);
    auto *layout = new QHBoxLayout(this);
    layout->addWidget(text_, 1);
    hide();
    connect(&session, &session::Session::recordingFailed, this, &RecordingNotice::showFailure);
    connect(&session, &session::Session::recordingStarted, this, &QWidget::hide);
    connect(&session, &session::Session::linkChanged, this, [this](link::Link *link) {
        if (!link) {
            hide(); // no link, nothing to record
        }
    });
}

void RecordingNotice::showFailure(const QString &reason)
{
    text_->setText(tr("<b>Not recording:</b> %1<br>Free space on the disk, make the session folder "
                      "writable, or start the station with another --session-dir. Recording starts again by "
                      "itself, into a new file, as soon as it can.")
                       .arg(asSentence(reason).toHtmlEscaped()));
    show();
}

} // namespace ronny::widgets
