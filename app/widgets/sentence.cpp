#include "widgets/sentence.hpp"

namespace ronny::widgets {

QString asSentence(const QString &text)
{
    const QString trimmed = text.trimmed();
    if (trimmed.isEmpty()) {
        return trimmed;
    }
    const QChar last = trimmed.back();
    const bool ended = last == QLatin1Char('.') || last == QLatin1Char('!') || last == QLatin1Char('?') ||
                       last == QChar(0x2026);
    return ended ? trimmed : trimmed + QLatin1Char('.');
}

} // namespace ronny::widgets
