#include "widgets/heading_text.hpp"

#include <QCoreApplication>
#include <cmath>

namespace ronny::widgets {

QString headingText(double degrees)
{
    // Eight compass points, counter-clockwise from north like the degrees.
    static const char *const kPoints[] = {QT_TR_NOOP("north"), QT_TR_NOOP("north-west"), QT_TR_NOOP("west"),
                                          QT_TR_NOOP("south-west"), QT_TR_NOOP("south"), QT_TR_NOOP("south-east"),
                                          QT_TR_NOOP("east"), QT_TR_NOOP("north-east")};
    const int whole = static_cast<int>(std::lround(degrees)) % 360;
    const int point = static_cast<int>(std::lround(degrees / 45.0)) % 8;
    return QCoreApplication::translate("HeadingText", "%1° (%2)")
        .arg(whole)
        .arg(QCoreApplication::translate("HeadingText", kPoints[point]));
}

} // namespace ronny::widgets
