#include "model/regulator_tuning.hpp"

#include <QLocale>

namespace ronny::model {

namespace {
QString nameOf(TuningValue value)
{
    switch (value) {
    case TuningValue::Kp: return QStringLiteral("KP");
    case TuningValue::Kd: return QStringLiteral("KD");
    case TuningValue::Trim: return QStringLiteral("trim");
    }
    return {};
}

QString secondsText(double seconds) { return QLocale().toString(seconds, 'f', 3) + QStringLiteral(" s"); }
} // namespace

RegulatorTuning::RegulatorTuning(QObject *parent) : QObject(parent) {}

std::optional<int> RegulatorTuning::reported(TuningValue value) const { return known(value).reported; }

std::optional<RegulatorTuning::Sent> RegulatorTuning::lastSent(TuningValue value) const { return known(value).sent; }

bool RegulatorTuning::awaitingConfirmation(TuningValue value) const { return known(value).awaiting; }

QString RegulatorTuning::describe(TuningValue value) const
{
    const Known &it = known(value);
    if (it.awaiting && it.sent) {
        return it.reported ? tr("%1 (sent, not yet confirmed; robot reported %2)").arg(it.sent->value).arg(*it.reported)
                           : tr("%1 (sent, not yet confirmed)").arg(it.sent->value);
    }
    if (it.reported) {
        return QString::number(*it.reported);
    }
    if (it.sent) {
        return tr("unknown (last sent %1 at %2)").arg(it.sent->value).arg(secondsText(it.sent->seconds));
    }
    return tr("unknown");
}

void RegulatorTuning::apply(const std::vector<recording::TimedEvent> &events)
{
    bool any = false;
    for (const recording::TimedEvent &timed : events) {
        if (timed.event.isError) {
            continue;
        }
        const double seconds = static_cast<double>(timed.timeUs) / 1e6;
        const ronny::Message &message = timed.event.message;
        const bool sent = timed.direction == recording::Direction::Sent;
        switch (ronny::idOf(message)) {
        case RONNY_MSG_SET_KP:
            if (sent) {
                noteSent(TuningValue::Kp, as<RONNY_MSG_SET_KP>(message).value * RONNY_GAIN_UNIT, seconds);
                any = true;
            }
            break;
        case RONNY_MSG_SET_KD:
            if (sent) {
                noteSent(TuningValue::Kd, as<RONNY_MSG_SET_KD>(message).value * RONNY_GAIN_UNIT, seconds);
                any = true;
            }
            break;
        case RONNY_MSG_SET_MOTOR_TRIM:
            if (sent) {
                noteSent(TuningValue::Trim, as<RONNY_MSG_SET_MOTOR_TRIM>(message).value, seconds);
                any = true;
            }
            break;
        case RONNY_MSG_REQUEST_REGULATOR_SETTINGS:
            if (sent) {
                addLog(seconds, tr("asked the robot for its settings"));
                any = true;
            }
            break;
        case RONNY_MSG_REGULATOR_SETTINGS:
            if (!sent) {
                const auto &report = as<RONNY_MSG_REGULATOR_SETTINGS>(message);
                noteReport(report.kp * RONNY_GAIN_UNIT, report.kd * RONNY_GAIN_UNIT, report.trim, seconds);
                any = true;
            }
            break;
        default:
            break;
        }
    }
    if (any) {
        emit changed();
    }
}

void RegulatorTuning::clear()
{
    known_ = {};
    log_.clear();
    logged_ = 0;
    emit changed();
}

void RegulatorTuning::noteSent(TuningValue value, int sent, double seconds)
{
    Known &it = known(value);
    it.sent = Sent{sent, seconds};
    it.awaiting = true;
    addLog(seconds, tr("sent %1 %2").arg(nameOf(value)).arg(sent));
}

void RegulatorTuning::noteReport(int kp, int kd, int trim, double seconds)
{
    const int values[kValueCount] = {kp, kd, trim};
    // The robot repeats its settings (at power-on, to each request): the log
    // says them again only when they changed or answer a value sent.
    bool news = false;
    for (std::size_t i = 0; i < known_.size(); ++i) {
        news = news || known_[i].awaiting || known_[i].reported != values[i];
        known_[i].reported = values[i];
        known_[i].awaiting = false;
    }
    if (news) {
        addLog(seconds, tr("robot reports KP %1, KD %2, trim %3").arg(kp).arg(kd).arg(trim));
    }
}

void RegulatorTuning::addLog(double seconds, const QString &text)
{
    if (log_.size() >= kMaxLogEntries) {
        log_.removeFirst();
    }
    log_.append(QStringLiteral("%1 %2").arg(secondsText(seconds), text));
    ++logged_;
}

} // namespace ronny::model
