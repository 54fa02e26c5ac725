#include "widgets/clock_text.hpp"

namespace ronny::widgets {

QString clockText(uint64_t timeUs)
{
    const uint64_t tenths = timeUs / 100000;
    return QStringLiteral("%1:%2.%3")
        .arg(tenths / 600)
        .arg((tenths / 10) % 60, 2, 10, QLatin1Char('0'))
        .arg(tenths % 10);
}

} // namespace ronny::widgets
