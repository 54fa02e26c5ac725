#include "widgets/mission_strip.hpp"

#include <QCoreApplication>
#include <QEvent>
#include <algorithm>

#include "widgets/mission_texts.hpp"

namespace ronny::widgets {

namespace {
constexpr int kMargin = 4;
constexpr int kCaptionGap = 6;   // between a caption and its value
constexpr int kFieldGap = 12;    // between fields of a row
constexpr int kRowGap = 2;

QString linkWords(model::Health health, bool replay)
{
    return replay ? MissionStrip::tr("replay") : QCoreApplication::translate("LinkHealth", model::healthName(health));
}
} // namespace

MissionStrip::MissionStrip(QWidget *parent) : QWidget(parent)
{
    // The widest texts each value can take (mission_texts.hpp), so its room
    // never changes: a mission of up to 99 minutes.
    addField(Field::Phase, tr("Phase"), phaseWords(mission::Phase::ABORTED_MANUAL_SWITCH,
                                                           mission::PhaseSource::Inferred),
             tr("What the robot is doing: as it reports, or \"inferred\" from what it sends (2015 robot)"));
    addField(Field::Clock, tr("Clock"), clockText(99 * 60 + 59.9),
             tr("Mission clock: from the start button (or the first motion) to the end of the rescue"));
    addField(Field::Score, tr("Score"), scoreText(mission::Score{}, mission::MissionResult::Finished),
             tr("Mapping time + 3 x rescue time with the competition's penalties and bonus; while the mission "
                "runs, the score if it ended now"));
    addField(Field::Link, tr("Link"), linkWords(model::Health::NoLink, false),
             tr("The link to the robot: live, quiet (nothing for half a second), lost, or a replay"));
    addField(Field::Mapping, tr("Mapping"), durationText(999.9, true),
             tr("From the start to the robot's crossing of the start line after mapping"));
    addField(Field::Rescue, tr("Rescue"), durationText(999.9, true),
             tr("From the end of mapping until the robot is fully back across the start line"));
    addField(Field::Squares, tr("Explored"), squaresText(888, 888),
             tr("Drivable squares the robot has mapped, of the maze's drivable squares when the station knows the maze"));
    addField(Field::Goal, tr("Goal found"), yesNo(false), tr("Whether the robot has found the goal"));
    addField(Field::Supplies, tr("Supplies"), tr("picked up"),
             tr("Whether the supplies were picked up and delivered into the goal"));
    QFont big = fields_[index(Field::Phase)].value->font();
    big.setBold(true);
    big.setPointSizeF(big.pointSizeF() * 1.1);
    fields_[index(Field::Phase)].value->setFont(big);
    fields_[index(Field::Clock)].value->setFont(big);
    fields_[index(Field::Score)].value->setFont(big);
    showLink(model::Health::NoLink, false);
    showStatus(mission::MissionStatus{});
    setSizePolicy(QSizePolicy::Preferred, QSizePolicy::Fixed);
}

void MissionStrip::addField(Field field, const QString &caption, const QString &widestValue, const QString &tip)
{
    Slot &slot = fields_[index(field)];
    slot.caption = new QLabel(caption, this);
    slot.value = new QLabel(this);
    slot.widestValue = widestValue;
    slot.caption->setToolTip(tip);
    slot.value->setToolTip(tip);
    slot.caption->setForegroundRole(QPalette::PlaceholderText);
}

void MissionStrip::showStatus(const mission::MissionStatus &status)
{
    const int heightBefore = heightForWidth(width());
    const auto set = [this](Field field, const QString &text) { fields_[index(field)].value->setText(text); };
    set(Field::Phase, phaseWords(status));
    set(Field::Clock, clockText(status.clockS));
    set(Field::Mapping, durationText(status.mappingS, status.mappingRunning));
    set(Field::Rescue, durationText(status.rescueS, status.rescueRunning));
    set(Field::Score, runningScoreText(status));
    set(Field::Squares, squaresText(status.squaresExplored, status.squaresDrivable));
    set(Field::Goal, yesNo(status.goalFound));
    set(Field::Supplies, suppliesText(status));
    fields_[index(Field::Score)].value->setToolTip(
        scoreBreakdown(status.score, status.mappingS, status.rescueS));
    // A value longer than its reserved room (a maze of more than 888
    // squares) widens its field: flow again, and ask for more room if the
    // fields now need another row.
    flow(width(), true);
    if (heightForWidth(width()) != heightBefore) {
        updateGeometry();
    }
}

void MissionStrip::showLink(model::Health health, bool replay)
{
    fields_[index(Field::Link)].value->setText(linkWords(health, replay));
}

int MissionStrip::fieldWidth(const Slot &slot) const
{
    // The label's own room around its text (QLabel::minimumSizeHint) comes
    // on top of the text's advance.
    const int around = std::max(0, slot.value->minimumSizeHint().width() -
                                       slot.value->fontMetrics().horizontalAdvance(slot.value->text()));
    const int value = around + std::max(slot.value->fontMetrics().horizontalAdvance(slot.widestValue),
                                        slot.value->fontMetrics().horizontalAdvance(slot.value->text()));
    return slot.caption->sizeHint().width() + kCaptionGap + value;
}

int MissionStrip::flow(int width, bool apply) const
{
    const int available = std::max(1, width - 2 * kMargin);
    int x = 0;
    int y = kMargin;
    int rowHeight = 0;
    for (const Slot &slot : fields_) {
        const int needed = fieldWidth(slot);
        const int height = std::max(slot.caption->sizeHint().height(), slot.value->sizeHint().height());
        if (x > 0 && x + needed > available) {
            y += rowHeight + kRowGap;
            x = 0;
            rowHeight = 0;
        }
        if (apply) {
            const int captionWidth = slot.caption->sizeHint().width();
            // Captions and values share a baseline: both centred in the row.
            slot.caption->setGeometry(kMargin + x, y, captionWidth, height);
            slot.value->setGeometry(kMargin + x + captionWidth + kCaptionGap, y, needed - captionWidth - kCaptionGap,
                                    height);
        }
        x += needed + kFieldGap;
        rowHeight = std::max(rowHeight, height);
    }
    return y + rowHeight + kMargin;
}

int MissionStrip::heightForWidth(int width) const { return flow(width, false); }

QSize MissionStrip::sizeHint() const
{
    int width = 2 * kMargin - kFieldGap;
    for (const Slot &slot : fields_) {
        width += fieldWidth(slot) + kFieldGap;
    }
    return QSize(width, flow(width, false));
}

// As narrow as the widest field: then every field has a row of its own.
QSize MissionStrip::minimumSizeHint() const
{
    int widest = 0;
    for (const Slot &slot : fields_) {
        widest = std::max(widest, fieldWidth(slot));
    }
    return QSize(widest + 2 * kMargin, flow(widest + 2 * kMargin, false));
}

void MissionStrip::resizeEvent(QResizeEvent *event)
{
    QWidget::resizeEvent(event);
    flow(width(), true);
}

void MissionStrip::changeEvent(QEvent *event)
{
    QWidget::changeEvent(event);
    if (event->type() == QEvent::FontChange || event->type() == QEvent::StyleChange) {
        updateGeometry();
        flow(width(), true);
    }
}

} // namespace ronny::widgets
