#include "widgets/tuning_input.hpp"

#include <QCoreApplication>
#include <QObject>

#include "session/command_frames.hpp"

namespace ronny::widgets {

namespace {
std::optional<long long> wholeNumber(const QString &text)
{
    bool ok = false;
    const long long value = text.trimmed().toLongLong(&ok);
    return ok ? std::optional<long long>(value) : std::nullopt;
}
} // namespace

TuningInput parseGain(const QString &text)
{
    if (text.trimmed().isEmpty()) {
        return {std::nullopt, QCoreApplication::translate("TuningInput", "Enter a gain: a multiple of %1 from 0 to %2.")
                                  .arg(session::kGainStep).arg(session::kMaxGain)};
    }
    const auto value = wholeNumber(text);
    if (!value) {
        return {std::nullopt, QCoreApplication::translate("TuningInput", "\"%1\" is not a whole number.").arg(text.trimmed())};
    }
    if (*value < 0 || *value > session::kMaxGain) {
        return {std::nullopt, QCoreApplication::translate("TuningInput", "Out of range: the gain must be from 0 to %1.").arg(session::kMaxGain)};
    }
    const int gain = static_cast<int>(*value);
    const auto byte = session::gainByte(gain);
    if (!byte) {
        const int below = gain / session::kGainStep * session::kGainStep;
        return {std::nullopt, QCoreApplication::translate("TuningInput", "Not a multiple of %1: try %2 or %3.")
                                  .arg(session::kGainStep).arg(below).arg(std::min(below + session::kGainStep, session::kMaxGain))};
    }
    return {int(*byte), QCoreApplication::translate("TuningInput", "sends byte %1").arg(*byte)};
}

TuningInput parseMotorTrim(const QString &text)
{
    if (text.trimmed().isEmpty()) {
        return {std::nullopt, QCoreApplication::translate("TuningInput", "Enter a trim from %1 to %2.").arg(session::kMinMotorTrim).arg(session::kMaxMotorTrim)};
    }
    const auto value = wholeNumber(text);
    if (!value) {
        return {std::nullopt, QCoreApplication::translate("TuningInput", "\"%1\" is not a whole number.").arg(text.trimmed())};
    }
    if (*value < session::kMinMotorTrim || *value > session::kMaxMotorTrim) {
        return {std::nullopt, QCoreApplication::translate("TuningInput", "Out of range: the trim must be from %1 to %2.")
                                  .arg(session::kMinMotorTrim).arg(session::kMaxMotorTrim)};
    }
    const int trim = static_cast<int>(*value);
    const QString side = trim < 0 ? QCoreApplication::translate("TuningInput", ", right motor faster")
                         : trim > 0 ? QCoreApplication::translate("TuningInput", ", left motor faster") : QString();
    return {trim, QCoreApplication::translate("TuningInput", "sends %1%2").arg(trim).arg(side)};
}

} // namespace ronny::widgets
