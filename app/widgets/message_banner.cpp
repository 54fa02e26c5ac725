#include "widgets/message_banner.hpp"

#include <QHBoxLayout>

namespace ronny::widgets {

MessageBanner::MessageBanner(QWidget *parent)
    : QFrame(parent), label_(new QLabel(this)), dismiss_(new QPushButton(tr("Dismiss"), this))
{
    setFrameShape(QFrame::StyledPanel);
    // Highlight colours of the desktop palette: readable in light and dark.
    setBackgroundRole(QPalette::Highlight);
    setForegroundRole(QPalette::HighlightedText);
    setAutoFillBackground(true);
    label_->setForegroundRole(QPalette::HighlightedText);
    label_->setWordWrap(true);
    label_->setTextInteractionFlags(Qt::TextSelectableByMouse);
    auto *layout = new QHBoxLayout(this);
    layout->setContentsMargins(8, 4, 4, 4);
    layout->addWidget(label_, 1);
    layout->addWidget(dismiss_);
    connect(dismiss_, &QPushButton::clicked, this, &QWidget::hide);
    hide();
}

void MessageBanner::showMessage(const QString &text)
{
    label_->setText(text);
    show();
}

} // namespace ronny::widgets
