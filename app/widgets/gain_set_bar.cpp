#include "widgets/gain_set_bar.hpp"

#include <QDir>
#include <QFileInfo>
#include <QGridLayout>
#include <QStandardItemModel>

#include "widgets/palette_colours.hpp"

namespace ronny::widgets {

GainSetBar::GainSetBar(QWidget *parent)
    : QWidget(parent), sets_(new QComboBox(this)), load_(new QPushButton(tr("Load"), this)),
      send_(new QPushButton(tr("Send set"), this)), name_(new QLineEdit(this)),
      save_(new QPushButton(tr("Save robot's gains"), this)), status_(new QLabel(this))
{
    sets_->setSizeAdjustPolicy(QComboBox::AdjustToMinimumContentsLengthWithIcon);
    sets_->setMinimumContentsLength(12);
    load_->setToolTip(tr("Put the set's values into the fields above (nothing is sent)"));
    send_->setToolTip(tr("Send the set's KP, KD and trim, then check that the robot runs all three"));
    name_->setPlaceholderText(tr("name of a new set"));
    name_->setMaxLength(kMaxGainSetNameLength);
    save_->setToolTip(tr("Keep what the robot reports it runs under this name"));
    status_->setWordWrap(true);
    status_->setAlignment(Qt::AlignLeft | Qt::AlignTop);
    status_->setFixedHeight(status_->fontMetrics().lineSpacing() * 2 + 2);
    status_->setSizePolicy(QSizePolicy::Ignored, QSizePolicy::Fixed);
    auto *layout = new QGridLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->addWidget(sets_, 0, 0);
    layout->addWidget(load_, 0, 1);
    layout->addWidget(send_, 0, 2);
    layout->addWidget(name_, 1, 0);
    layout->addWidget(save_, 1, 1, 1, 2);
    layout->addWidget(status_, 2, 0, 1, 3);
    layout->setColumnStretch(0, 1);
    connect(load_, &QPushButton::clicked, this, [this] {
        if (const auto set = chosen()) {
            emit loadRequested(*set);
            setStatus(tr("Loaded \"%1\" into the fields: %2. Send to change the robot.").arg(set->name, set->values()));
        }
    });
    connect(send_, &QPushButton::clicked, this, [this] {
        if (const auto set = chosen(); set && sending_) {
            emit sendRequested(*set);
        }
    });
    connect(save_, &QPushButton::clicked, this, &GainSetBar::save);
    connect(name_, &QLineEdit::returnPressed, this, &GainSetBar::save);
    connect(name_, &QLineEdit::textChanged, this, &GainSetBar::updateButtons);
    connect(sets_, &QComboBox::currentIndexChanged, this, &GainSetBar::updateButtons);
    updateButtons();
}

void GainSetBar::setFolder(const QString &directory)
{
    folder_ = GainSetFolder(directory);
    refresh();
}

void GainSetBar::refresh()
{
    const QString before = chosen() ? chosen()->name : QString();
    files_ = folder_.list();
    sets_->clear();
    QStringList refused;
    for (const GainSetFile &file : std::as_const(files_)) {
        const QString name = QFileInfo(file.path).fileName();
        if (file.set) {
            sets_->addItem(tr("%1 (%2)").arg(file.set->name, file.set->values()));
            sets_->setItemData(sets_->count() - 1, file.set->values(), Qt::ToolTipRole);
            continue;
        }
        // Listed, greyed and not choosable, with why.
        sets_->addItem(tr("%1: refused").arg(name));
        sets_->setItemData(sets_->count() - 1, file.problem, Qt::ToolTipRole);
        if (auto *items = qobject_cast<QStandardItemModel *>(sets_->model())) {
            items->item(sets_->count() - 1)->setEnabled(false);
        }
        refused << tr("%1: %2").arg(name, file.problem);
    }
    if (before.isEmpty() || !choose(before)) {
        for (const GainSetFile &file : std::as_const(files_)) {
            if (file.set && choose(file.set->name)) {
                break; // the first that can be chosen
            }
        }
    }
    if (!refused.isEmpty()) {
        setStatus(tr("Refused: %1").arg(refused.join(QStringLiteral("; "))), true);
    }
    updateButtons();
}

std::optional<GainSet> GainSetBar::chosen() const
{
    const int index = sets_->currentIndex();
    return index >= 0 && index < files_.size() ? files_[index].set : std::nullopt;
}

bool GainSetBar::choose(const QString &name)
{
    for (int i = 0; i < files_.size(); ++i) {
        if (files_[i].set && files_[i].set->name == name) {
            sets_->setCurrentIndex(i);
            return true;
        }
    }
    return false;
}

void GainSetBar::setRobotValues(std::optional<GainSet> robot)
{
    robot_ = std::move(robot);
    updateButtons();
}

void GainSetBar::setSendingEnabled(bool enabled)
{
    sending_ = enabled;
    updateButtons();
}

void GainSetBar::setStatus(const QString &text, bool problem)
{
    status_->setText(text);
    status_->setToolTip(text);
    status_->setStyleSheet(problem ? QStringLiteral("color: %1;").arg(errorTextColour(palette()).name()) : QString());
}

void GainSetBar::updateButtons()
{
    const bool choosable = chosen().has_value();
    load_->setEnabled(choosable);
    send_->setEnabled(choosable && sending_);
    save_->setEnabled(robot_.has_value() && !name_->text().trimmed().isEmpty());
    save_->setToolTip(robot_ ? tr("Keep %1 (what the robot reports it runs) under this name").arg(robot_->values())
                             : tr("The robot has not reported its settings yet"));
}

void GainSetBar::save()
{
    if (!robot_) {
        setStatus(tr("Nothing to save: the robot has not reported its settings yet."), true);
        return;
    }
    GainSet set = *robot_;
    set.name = name_->text().trimmed();
    set.saved = QDateTime::currentDateTime();
    QString path;
    const QString problem = folder_.save(set, &path);
    if (!problem.isEmpty()) {
        setStatus(tr("Not saved: %1").arg(problem), true);
        return;
    }
    name_->clear();
    refresh();
    choose(set.name);
    setStatus(tr("Saved \"%1\": %2 (%3).").arg(set.name, set.values(), QDir::toNativeSeparators(path)));
}

} // namespace ronny::widgets
