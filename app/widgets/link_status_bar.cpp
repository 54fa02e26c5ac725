#include "widgets/link_status_bar.hpp"

#include <QHBoxLayout>

namespace ronny::widgets {

namespace {
QString rate(double perSecond, const QString &unit)
{
    if (perSecond >= 10000) {
        return QStringLiteral("%1 k%2/s").arg(perSecond / 1000, 0, 'f', 1).arg(unit);
    }
    return QStringLiteral("%1 %2/s").arg(perSecond, 0, 'f', 0).arg(unit);
}
} // namespace

LinkStatusBar::LinkStatusBar(const model::LinkStats &stats, const model::LinkHealth &health, QWidget *parent)
    : QWidget(parent), stats_(stats), linkHealth_(health), state_(new ElidedLabel(this)),
      health_(new ElidedLabel(this)), traffic_(new ElidedLabel(this)), errors_(new ElidedLabel(this)),
      suspect_(new ElidedLabel(this))
{
    auto *layout = new QHBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->addWidget(state_);
    layout->addWidget(health_);
    layout->addWidget(traffic_);
    layout->addWidget(errors_);
    suspect_->setExplanation(tr("Frames with readings no robot can produce (a lost byte on the link): "
                            "kept out of the map, the sensors and the plot, marked in the inspector"));
    layout->addWidget(suspect_);
    connect(&stats_, &model::LinkStats::changed, this, &LinkStatusBar::refresh);
    connect(&linkHealth_, &model::LinkHealth::changed, this, &LinkStatusBar::refreshHealth);
    showState(link::LinkState::Closed);
    refresh();
    refreshHealth();
}

void LinkStatusBar::refreshHealth()
{
    const model::Health health = linkHealth_.health();
    if (health == model::Health::NoLink) {
        health_->setText(QString());
        return;
    }
    const QString name = QString::fromLatin1(model::healthName(health));
    // While data flows the age changes with every tick: a steady text then
    // repaints and relays out nothing.
    const std::optional<qint64> ageMs = linkHealth_.ageMs();
    if (health == model::Health::Live && ageMs && *ageMs < 1000) {
        health_->setText(tr("%1 · last message under 1 s ago").arg(name));
        return;
    }
    const QString age = linkHealth_.ageText();
    // Setting the same text again repaints nothing.
    health_->setText(age.isEmpty() ? tr("%1 · no message yet").arg(name)
                                   : tr("%1 · last message %2 ago").arg(name, age));
}

void LinkStatusBar::showState(link::LinkState state)
{
    state_->setText(tr("Link: %1").arg(QString::fromLatin1(link::linkStateName(state))));
    // The link's state is short and the first thing to read: never elided
    // ("Link: o…"); the longer fields beside it give way.
    state_->setMinimumWidth(state_->fontMetrics().horizontalAdvance(state_->text()) + 2 * state_->margin() + 2);
}

void LinkStatusBar::refresh()
{
    traffic_->setText(tr("in %1 · out %2 · %3")
                          .arg(rate(stats_.bytesInPerSecond(), QStringLiteral("B")),
                               rate(stats_.bytesOutPerSecond(), QStringLiteral("B")),
                               rate(stats_.messagesPerSecond(), tr("msg"))));
    QStringList parts;
    for (int kind = 0; kind < RONNY_ERROR_KIND_COUNT; ++kind) {
        parts << QStringLiteral("%1 %2")
                     .arg(QString::fromLatin1(ronny_error_name(static_cast<ronny_error_kind>(kind)))
                              .replace(QLatin1Char('_'), QLatin1Char(' ')))
                     .arg(stats_.totals().errors[static_cast<size_t>(kind)]);
    }
    QString text = tr("errors: %1").arg(parts.join(QStringLiteral(", ")));
    if (stats_.totals().droppedEvents > 0) {
        text += tr(" · %1 messages not shown (too fast; all recorded)").arg(stats_.totals().droppedEvents);
    }
    errors_->setText(text);
    suspect_->setText(tr("suspect frames: %1").arg(stats_.totals().suspect));
}

} // namespace ronny::widgets
