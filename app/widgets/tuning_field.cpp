#include "widgets/tuning_field.hpp"

#include <QGridLayout>

#include "widgets/palette_colours.hpp"

namespace ronny::widgets {

namespace {
// A line whose height is one line of text whatever it says.
void keepOneLine(ElidedLabel *label)
{
    label->setFixedHeight(label->fontMetrics().lineSpacing() + 2);
    label->setSizePolicy(QSizePolicy::Ignored, QSizePolicy::Fixed);
}
} // namespace

TuningField::TuningField(Parser parser, const QString &initialText, QWidget *parent)
    : QWidget(parent), parser_(std::move(parser)), edit_(new QLineEdit(initialText, this)), mark_(new QLabel(this)),
      send_(new QPushButton(tr("Send"), this)), message_(new ElidedLabel(this)), robot_(new ElidedLabel(this))
{
    // Room for the longest valid entry ("-128", "8160") however narrow the dock gets.
    edit_->setMinimumWidth(edit_->fontMetrics().horizontalAdvance(QStringLiteral("-88888")) + 16);
    edit_->setMaximumWidth(90);
    // The mark's room is kept when it shows nothing.
    mark_->setFixedWidth(mark_->fontMetrics().horizontalAdvance(tr("\u2260 robot")) + 6);
    keepOneLine(message_);
    keepOneLine(robot_);
    robot_->setText(tr("robot: unknown"));
    auto *layout = new QGridLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->setVerticalSpacing(1);
    layout->addWidget(edit_, 0, 0);
    layout->addWidget(mark_, 0, 1);
    layout->addWidget(send_, 0, 3);
    layout->setColumnStretch(2, 1);
    layout->addWidget(message_, 1, 0, 1, 4);
    layout->addWidget(robot_, 2, 0, 1, 4);
    connect(edit_, &QLineEdit::textChanged, this, &TuningField::check);
    connect(edit_, &QLineEdit::textEdited, this, [this] { following_ = false; });
    connect(edit_, &QLineEdit::returnPressed, this, &TuningField::trySend);
    connect(send_, &QPushButton::clicked, this, &TuningField::trySend);
    check();
}

void TuningField::check()
{
    const TuningInput input = parser_(edit_->text());
    // A replay shows what was recorded, nothing to send or to refuse.
    const QString text = replay_ ? (robotValue_ ? tr("recorded at the replay's clock") : tr("not reported yet in the recording"))
                                 : input.message;
    message_->setText(text);
    message_->setStyleSheet(input.accepted() || replay_
                                ? QString()
                                : QStringLiteral("color: %1;").arg(errorTextColour(palette()).name()));
    updateMark();
}

void TuningField::trySend()
{
    const TuningInput input = parser_(edit_->text());
    check();
    if (input.accepted() && send_->isEnabled() && !replay_) {
        emit valueAccepted(*input.wireValue, edit_->text().trimmed());
    }
}

std::optional<int> TuningField::typedValue() const
{
    bool ok = false;
    const int value = edit_->text().trimmed().toInt(&ok);
    return ok ? std::optional<int>(value) : std::nullopt;
}

bool TuningField::differsFromRobot() const { return robotValue_ && typedValue() != robotValue_; }

void TuningField::showRobot(std::optional<int> value, const QString &line)
{
    robotValue_ = value;
    robot_->setText(line);
    if (value && typedValue() == value) {
        following_ = true; // the robot runs what was typed: follow it again
    }
    if (replay_) {
        edit_->setText(value ? QString::number(*value) : QString());
    } else if (value && following_ && typedValue() != value) {
        edit_->setText(QString::number(*value));
    }
    check();
}

void TuningField::setTypedValue(int value)
{
    edit_->setText(QString::number(value));
    following_ = robotValue_ == value;
    updateMark();
}

void TuningField::setReplay(bool replay)
{
    replay_ = replay;
    edit_->setReadOnly(replay);
    following_ = true; // after a replay the live robot's value comes in again
    if (replay) {
        edit_->setText(robotValue_ ? QString::number(*robotValue_) : QString());
    }
    edit_->setToolTip(replay ? tr("A replay shows the recording's value at the replay's clock") : QString());
    check();
}

void TuningField::updateMark()
{
    const bool differs = differsFromRobot() && !replay_;
    mark_->setText(differs ? tr("\u2260 robot") : QString());
    mark_->setStyleSheet(differs ? QStringLiteral("color: %1; font-weight: bold;").arg(errorTextColour(palette()).name())
                                 : QString());
    mark_->setToolTip(differs ? tr("%1 is typed; the robot runs %2. Send to change it.")
                                    .arg(edit_->text().trimmed())
                                    .arg(*robotValue_)
                              : QString());
}

} // namespace ronny::widgets
