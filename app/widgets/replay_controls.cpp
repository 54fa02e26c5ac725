#include "widgets/replay_controls.hpp"

#include "widgets/palette_colours.hpp"

#include <QHBoxLayout>
#include <QVBoxLayout>
#include <algorithm>

#include "recording/record.hpp"
#include "widgets/sentence.hpp"

namespace ronny::widgets {

namespace {
// The slider counts milliseconds: fine enough for a step of one message at
// the relay rate, coarse enough for an int over any real session.
constexpr uint64_t kUsPerSliderStep = 1000;
const double kSpeeds[] = {0.25, 0.5, 1, 2, 4, 8, 16, 32, 64};
constexpr int kDefaultSpeedIndex = 2;
} // namespace

ReplayControls::ReplayControls(QWidget *parent)
    : QWidget(parent), play_(new QPushButton(tr("Play"), this)), step_(new QPushButton(tr("Step"), this)),
      start_(new QPushButton(tr("|<"), this)), end_(new QPushButton(tr(">|"), this)),
      speed_(new QComboBox(this)), slider_(new ReplaySeekBar(this)), clock_(new ElidedLabel(this)),
      damage_(new QLabel(this))
{
    start_->setToolTip(tr("Jump to the start"));
    end_->setToolTip(tr("Jump to the end"));
    step_->setToolTip(tr("Replay the next received message"));
    for (double speed : kSpeeds) {
        speed_->addItem(QStringLiteral("%1x").arg(speed), speed);
    }
    speed_->setCurrentIndex(kDefaultSpeedIndex);
    damage_->setStyleSheet(QStringLiteral("color: %1").arg(errorTextColour(palette()).name()));

    // Two rows, for the top of the window's right column: the buttons, the
    // speed and the damage (elided; all of it in the tool tip), then the
    // slider and the clock (in one row with the buttons, the controls made
    // the column wider than a laptop's with a larger font).
    slider_->setMinimumWidth(120);
    damage_->setWordWrap(false);
    damage_->setSizePolicy(QSizePolicy::Ignored, QSizePolicy::Preferred);
    auto *buttons = new QHBoxLayout;
    for (QPushButton *button : {start_, play_, step_, end_}) {
        // As wide as the longest text the button shows, not the style's
        // minimum: the row fits a laptop's column.
        const int text = std::max(button->fontMetrics().horizontalAdvance(button->text()),
                                  button->fontMetrics().horizontalAdvance(tr("Pause")));
        button->setMinimumWidth(text + 24);
        button->setSizePolicy(QSizePolicy::Preferred, QSizePolicy::Fixed);
        buttons->addWidget(button);
    }
    buttons->addWidget(speed_);
    // The position always fits; a seek's or the reading's progress may be
    // elided (its tooltip has all).
    clock_->setMinimumWidth(clock_->fontMetrics().horizontalAdvance(QStringLiteral("00:00.0 / 00:00.0")) + 4);
    buttons->addWidget(damage_, 1);
    auto *seeking = new QHBoxLayout;
    seeking->addWidget(slider_, 1);
    seeking->addWidget(clock_);
    auto *rows = new QVBoxLayout(this);
    rows->setContentsMargins(2, 2, 2, 2);
    rows->addLayout(buttons);
    rows->addLayout(seeking);

    connect(play_, &QPushButton::clicked, this, [this] {
        if (replay_) {
            replay_->isPlaying() ? replay_->pause() : replay_->play();
        }
    });
    connect(step_, &QPushButton::clicked, this, [this] {
        if (replay_) {
            replay_->stepToNextMessage();
        }
    });
    connect(start_, &QPushButton::clicked, this, [this] {
        if (replay_) {
            replay_->jumpToStart();
        }
    });
    connect(end_, &QPushButton::clicked, this, [this] {
        if (replay_) {
            replay_->jumpToEnd();
        }
    });
    connect(speed_, &QComboBox::currentIndexChanged, this, [this] {
        if (replay_) {
            replay_->setSpeed(speed_->currentData().toDouble());
        }
    });
    connect(slider_, &QSlider::valueChanged, this, [this](int value) {
        if (replay_) {
            replay_->seek(static_cast<uint64_t>(value) * kUsPerSliderStep);
        }
    });
    attach(nullptr);
}

void ReplayControls::attach(link::ReplayLink *replay)
{
    if (replay_) {
        replay_->disconnect(this);
    }
    replay_ = replay;
    const bool movable = replay && replay->isScanned();
    for (QWidget *widget : {static_cast<QWidget *>(play_), static_cast<QWidget *>(step_),
                            static_cast<QWidget *>(start_), static_cast<QWidget *>(end_),
                            static_cast<QWidget *>(speed_), static_cast<QWidget *>(slider_)}) {
        widget->setEnabled(movable);
    }
    if (!movable) {
        slider_->setMarks({}, kUsPerSliderStep);
        damage_->clear();
        damage_->hide();
        if (!replay) {
            clock_->setText(tr("No replay"));
            return;
        }
        // The length and the marks come when the whole file was read.
        showScanProgress(replay->scanPercent());
        connect(replay, &link::ReplayLink::scanProgress, this, &ReplayControls::showScanProgress);
        connect(replay, &link::ReplayLink::scanned, this, [this] { attach(replay_); });
        return;
    }
    slider_->blockSignals(true);
    slider_->setRange(0, static_cast<int>(replay->durationUs() / kUsPerSliderStep));
    slider_->blockSignals(false);
    slider_->setMarks(replay->timeline().marks(), kUsPerSliderStep);
    replay->setSpeed(speed_->currentData().toDouble());
    connect(replay, &link::ReplayLink::positionChanged, this, &ReplayControls::showPosition);
    connect(replay, &link::ReplayLink::playingChanged, this, &ReplayControls::showPlaying);
    connect(replay, &link::ReplayLink::seekProgress, this, &ReplayControls::showSeekProgress);
    connect(replay, &link::ReplayLink::seekFinished, this, &ReplayControls::showSeekFinished);
    showPosition(replay->positionUs());
    showPlaying(replay->isPlaying());
    showDamage();
}

QString ReplayControls::positionText(uint64_t timeUs) const
{
    return QStringLiteral("%1 / %2").arg(clockText(timeUs), clockText(replay_ ? replay_->durationUs() : 0));
}

void ReplayControls::showPosition(quint64 timeUs)
{
    slider_->blockSignals(true);
    slider_->setValue(static_cast<int>(timeUs / kUsPerSliderStep));
    slider_->blockSignals(false);
    clock_->setText(positionText(timeUs));
}

void ReplayControls::showSeekProgress(int percent)
{
    step_->setEnabled(false);
    clock_->setText(tr("%1, seeking... %2 %").arg(positionText(replay_->positionUs())).arg(percent));
}

void ReplayControls::showSeekFinished()
{
    step_->setEnabled(true);
    showPosition(replay_->positionUs());
}

void ReplayControls::showScanProgress(int percent)
{
    clock_->setText(tr("reading the recording... %1 %").arg(percent));
}

void ReplayControls::showPlaying(bool playing) { play_->setText(playing ? tr("Pause") : tr("Play")); }

void ReplayControls::showDamage()
{
    QStringList lines;
    for (const auto &damage : replay_->timeline().damage()) {
        // describe() begins "damaged at byte ...".
        lines << asSentence(tr("The file is %1").arg(QString::fromStdString(recording::describe(damage))));
    }
    damage_->setText(lines.join(QLatin1Char(' ')));
    damage_->setToolTip(lines.join(QLatin1Char('\n')));
    damage_->setVisible(!lines.isEmpty());
}

} // namespace ronny::widgets
