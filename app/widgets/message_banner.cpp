#include "widgets/message_banner.hpp"

#include <QEvent>
#include <QHBoxLayout>

#include "widgets/palette_colours.hpp"

namespace ronny::widgets {

MessageBanner::MessageBanner(QWidget *parent)
    : QFrame(parent), label_(new SummaryLabel(kShownLines, this)), details_(new QPushButton(tr("Details..."), this)),
      dismiss_(new QPushButton(tr("Dismiss"), this))
{
    setObjectName(QStringLiteral("messageBanner"));
    setFrameShape(QFrame::StyledPanel);
    setAutoFillBackground(true);
    applyColours();
    label_->setTextInteractionFlags(Qt::TextSelectableByMouse);
    details_->setToolTip(tr("Show the whole message"));
    details_->hide();
    auto *layout = new QHBoxLayout(this);
    layout->setContentsMargins(8, 4, 4, 4);
    layout->addWidget(label_, 1);
    layout->addWidget(details_);
    layout->addWidget(dismiss_);
    connect(label_, &SummaryLabel::cutChanged, details_, &QWidget::setVisible);
    connect(details_, &QPushButton::clicked, this, &MessageBanner::showDetails);
    connect(dismiss_, &QPushButton::clicked, this, &QWidget::hide);
    hide();
}

void MessageBanner::showMessage(const QString &text)
{
    label_->setFullText(text);
    details_->setVisible(label_->isCut());
    show();
}

void MessageBanner::showDetails()
{
    if (!detailsWindow_) {
        detailsWindow_ = new QMessageBox(QMessageBox::Warning, tr("Message"), QString(), QMessageBox::Close, this);
        detailsWindow_->setAttribute(Qt::WA_DeleteOnClose);
    }
    // The first line says what happened; the rest (a maze's problems, a
    // system's reason) is the detail, to scroll and copy.
    const QString whole = text().trimmed();
    const qsizetype end = whole.indexOf(QLatin1Char('\n'));
    detailsWindow_->setText(end < 0 ? whole : whole.left(end));
    detailsWindow_->setDetailedText(end < 0 ? QString() : whole.mid(end + 1));
    detailsWindow_->setTextInteractionFlags(Qt::TextSelectableByMouse);
    detailsWindow_->open();
}

void MessageBanner::changeEvent(QEvent *event)
{
    QFrame::changeEvent(event);
    if (event->type() == QEvent::PaletteChange && !colouring_) {
        applyColours(); // a new desktop theme
    }
}

void MessageBanner::applyColours()
{
    colouring_ = true;
    applyNoticeColours(*this, problemNoticeColours(parentWidget() ? parentWidget()->palette() : palette()));
    colouring_ = false;
}

} // namespace ronny::widgets
