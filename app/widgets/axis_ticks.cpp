#include "widgets/axis_ticks.hpp"

#include <QLocale>
#include <cmath>

namespace ronny::widgets {

double niceStep(double span, int maxTicks)
{
    const double rough = span / std::max(1, maxTicks);
    const double power = std::pow(10.0, std::floor(std::log10(rough)));
    for (double multiple : {1.0, 2.0, 5.0, 10.0}) {
        if (multiple * power >= rough) {
            return multiple * power;
        }
    }
    return 10 * power;
}

std::vector<double> ticksIn(double from, double to, double step)
{
    std::vector<double> ticks;
    // Counted from an integer so that rounding never drops or adds a tick.
    for (double n = std::ceil(from / step - 1e-9); n * step <= to + step * 1e-9; n += 1) {
        ticks.push_back(n * step);
    }
    return ticks;
}

QString timeTickLabel(double seconds, double step)
{
    if (step >= 60) {
        const qint64 whole = std::llround(seconds);
        const qint64 minutes = whole / 60;
        return QStringLiteral("%1:%2").arg(minutes).arg(std::llabs(whole % 60), 2, 10, QLatin1Char('0'));
    }
    const int decimals = step >= 1 ? 0 : static_cast<int>(std::ceil(-std::log10(step) - 1e-9));
    return QStringLiteral("%1 s").arg(QLocale().toString(seconds, 'f', decimals));
}

} // namespace ronny::widgets
