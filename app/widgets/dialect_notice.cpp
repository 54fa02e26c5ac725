#include "widgets/dialect_notice.hpp"

#include <QHBoxLayout>

#include "widgets/palette_colours.hpp"

namespace ronny::widgets {

namespace {
QString dialectInWords(ronny_dialect dialect)
{
    return dialect == RONNY_DIALECT_2015 ? QObject::tr("the 2015 robot's dialect") : QObject::tr("the standard dialect");
}
} // namespace

DialectNotice::DialectNotice(QWidget *parent)
    : QFrame(parent), label_(new SummaryLabel(2, this)), switch_(new QPushButton(this)),
      dismiss_(new QPushButton(tr("Dismiss"), this))
{
    setObjectName(QStringLiteral("dialectNotice"));
    setFrameShape(QFrame::StyledPanel);
    applyNoticeColours(*this, problemNoticeColours(parent ? parent->palette() : palette()));
    auto *layout = new QHBoxLayout(this);
    layout->setContentsMargins(8, 4, 4, 4);
    layout->addWidget(label_, 1);
    layout->addWidget(switch_);
    layout->addWidget(dismiss_);
    connect(switch_, &QPushButton::clicked, this, [this] {
        hide();
        emit switchRequested(suggested_);
    });
    connect(dismiss_, &QPushButton::clicked, this, &QWidget::hide);
    hide();
}

void DialectNotice::showSuggestion(ronny_dialect dialect, const QString &evidence)
{
    suggested_ = dialect;
    label_->setFullText(tr("The robot's bytes look like %1: %2. The link decodes them as the other dialect "
                           "(decoder errors).")
                            .arg(dialectInWords(dialect), evidence));
    switch_->setText(dialect == RONNY_DIALECT_2015 ? tr("Switch to 2015") : tr("Switch to standard"));
    show();
}

} // namespace ronny::widgets
