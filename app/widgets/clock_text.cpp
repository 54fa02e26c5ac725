#include "widgets/clock_text.hpp"

#include <QLocale>

namespace ronny::widgets {

QString clockText(uint64_t timeUs)
{
    const uint64_t tenths = timeUs / 100000;
    // The tenths after the locale's decimal sign: "0:05.2", in Swedish "0:05,2".
    return QStringLiteral("%1:%2%3%4")
        .arg(tenths / 600)
        .arg((tenths / 10) % 60, 2, 10, QLatin1Char('0'))
        .arg(QLocale().decimalPoint())
        .arg(tenths % 10);
}

} // namespace ronny::widgets
