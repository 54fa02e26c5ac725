#include "station/bringup_step.hpp"

#include <QFormLayout>
#include <QHBoxLayout>
#include <QVBoxLayout>

#include "session/session.hpp"

namespace ronny::station {

BringupStep::BringupStep(const QString &title, BringupScene scene, BringupContext &context, QWidget *parent)
    : QWidget(parent), context_(context), title_(title), picture_(new BringupPicture(scene, this)),
      instructions_(new QLabel(this)), live_(new QLabel(this)), result_(new QLabel(this)),
      buttons_(new QHBoxLayout), inputs_(new QFormLayout)
{
    auto *heading = new QLabel(QStringLiteral("<b>%1</b>").arg(title.toHtmlEscaped()), this);
    instructions_->setWordWrap(true);
    live_->setWordWrap(true);
    result_->setWordWrap(true);
    live_->setObjectName(QStringLiteral("bringupLive"));
    result_->setObjectName(QStringLiteral("bringupResult"));

    auto *text = new QVBoxLayout;
    text->addWidget(heading);
    text->addWidget(instructions_);
    text->addLayout(inputs_);
    text->addLayout(buttons_);
    text->addWidget(live_);
    text->addWidget(result_);
    text->addStretch(1);
    buttons_->addStretch(1);

    auto *row = new QHBoxLayout(this);
    row->addWidget(picture_, 0, Qt::AlignTop);
    row->addLayout(text, 1);
}

void BringupStep::onMessage(const ronny::Message &, uint64_t, bool) {}

QPushButton *BringupStep::addButton(const QString &text)
{
    auto *button = new QPushButton(text, this);
    buttons_->insertWidget(buttons_->count() - 1, button);
    return button;
}

void BringupStep::addInput(const QString &label, QWidget *input)
{
    inputs_->addRow(label, input);
}

void BringupStep::conclude(const bringup::StepOutcome &outcome)
{
    outcome_ = outcome;
    const QString reason = QString::fromStdString(outcome.reason).toHtmlEscaped();
    result_->setText(outcome.passed ? tr("<b>Passed:</b> %1").arg(reason) : tr("<b>Failed:</b> %1").arg(reason));
    emit concluded();
}

void BringupStep::clearOutcome()
{
    outcome_.reset();
    result_->clear();
}

bool BringupStep::send(const QByteArray &frame)
{
    if (context_.session.send(frame))
        return true;
    showRefusal();
    return false;
}

void BringupStep::showRefusal()
{
    const QString why = context_.session.driveRefusal();
    result_->setText(tr("<b>Not sent:</b> %1")
                         .arg(why.isEmpty() ? tr("the link does not take commands now.") : why.toHtmlEscaped()));
}

} // namespace ronny::station
