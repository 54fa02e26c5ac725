#include "widgets/link_status_bar.hpp"

#include <QCoreApplication>
#include <QHBoxLayout>
#include <QLocale>

namespace ronny::widgets {

namespace {
QString rate(double perSecond, const QString &unit)
{
    if (perSecond >= 10000) {
        return QStringLiteral("%1 k%2/s").arg(QLocale().toString(perSecond / 1000, 'f', 1)).arg(unit);
    }
    return QStringLiteral("%1 %2/s").arg(QLocale().toString(perSecond, 'f', 0)).arg(unit);
}

// The decoder's error kinds in the station's language ("unknown header").
QString decoderErrorWords(ronny_error_kind kind)
{
    switch (kind) {
    case RONNY_ERROR_UNKNOWN_HEADER: return LinkStatusBar::tr("unknown header");
    case RONNY_ERROR_INVALID_PAYLOAD: return LinkStatusBar::tr("invalid payload");
    case RONNY_ERROR_TRUNCATED: return LinkStatusBar::tr("truncated");
    case RONNY_ERROR_KIND_COUNT: break;
    }
    return QString::fromLatin1(ronny_error_name(kind));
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
    const QString name = QCoreApplication::translate("LinkHealth", model::healthName(health));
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
    state_->setText(tr("Link: %1").arg(QCoreApplication::translate("LinkState", link::linkStateName(state))));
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
    // The kinds that happened, "errors: none" while there are none: the
    // whole line fits a laptop's status bar with a larger font. The
    // tooltip counts every kind.
    QStringList all;
    QStringList happened;
    for (int kind = 0; kind < RONNY_ERROR_KIND_COUNT; ++kind) {
        const auto count = stats_.totals().errors[static_cast<size_t>(kind)];
        const QString part =
            QStringLiteral("%1 %2").arg(decoderErrorWords(static_cast<ronny_error_kind>(kind))).arg(count);
        all << part;
        if (count > 0) {
            happened << part;
        }
    }
    errors_->setExplanation(tr("Decoder errors: %1").arg(all.join(QStringLiteral(", "))));
    QString text = happened.isEmpty() ? tr("errors: none") : tr("errors: %1").arg(happened.join(QStringLiteral(", ")));
    if (stats_.totals().droppedEvents > 0) {
        text += tr(" · %1 messages not shown (too fast; all recorded)").arg(stats_.totals().droppedEvents);
    }
    errors_->setText(text);
    suspect_->setText(tr("suspect frames: %1").arg(stats_.totals().suspect));
}

} // namespace ronny::widgets
