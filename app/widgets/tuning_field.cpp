#include "widgets/tuning_field.hpp"

#include "widgets/palette_colours.hpp"

#include <QHBoxLayout>

namespace ronny::widgets {

TuningField::TuningField(Parser parser, const QString &initialText, QWidget *parent)
    : QWidget(parent), parser_(std::move(parser)), edit_(new QLineEdit(initialText, this)),
      message_(new QLabel(this)), send_(new QPushButton(tr("Send"), this))
{
    // Room for the longest valid entry ("-128", "8160") however narrow the dock gets.
    edit_->setMinimumWidth(edit_->fontMetrics().horizontalAdvance(QStringLiteral("-88888")) + 16);
    edit_->setMaximumWidth(90);
    message_->setMinimumWidth(110);
    message_->setWordWrap(true);
    auto *layout = new QHBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->addWidget(edit_);
    layout->addWidget(message_, 1);
    layout->addWidget(send_);
    connect(edit_, &QLineEdit::textChanged, this, &TuningField::check);
    connect(edit_, &QLineEdit::returnPressed, this, &TuningField::trySend);
    connect(send_, &QPushButton::clicked, this, &TuningField::trySend);
    check();
}

void TuningField::check()
{
    const TuningInput input = parser_(edit_->text());
    message_->setText(input.message);
    message_->setStyleSheet(input.accepted() ? QString()
                                             : QStringLiteral("color: %1;").arg(errorTextColour(palette()).name()));
}

void TuningField::trySend()
{
    const TuningInput input = parser_(edit_->text());
    check();
    if (input.accepted() && send_->isEnabled()) {
        emit valueAccepted(*input.wireValue, edit_->text().trimmed());
    }
}

} // namespace ronny::widgets
