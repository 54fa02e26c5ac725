#include "widgets/heading_text.hpp"

#include <QCoreApplication>
#include <cmath>

namespace ronny::widgets {

QString headingText(double degrees)
{
    // Eight compass points, counter-clockwise from north like the degrees.
    static const char *const kPoints[] = {QT_TRANSLATE_NOOP("HeadingText", "north"), QT_TRANSLATE_NOOP("HeadingText", "north-west"), QT_TRANSLATE_NOOP("HeadingText", "west"),
                                          QT_TRANSLATE_NOOP("HeadingText", "south-west"), QT_TRANSLATE_NOOP("HeadingText", "south"), QT_TRANSLATE_NOOP("HeadingText", "south-east"),
                                          QT_TRANSLATE_NOOP("HeadingText", "east"), QT_TRANSLATE_NOOP("HeadingText", "north-east")};
    const int whole = static_cast<int>(std::lround(degrees)) % 360;
    const int point = static_cast<int>(std::lround(degrees / 45.0)) % 8;
    return QCoreApplication::translate("HeadingText", "%1° (%2)")
        .arg(whole)
        .arg(QCoreApplication::translate("HeadingText", kPoints[point]));
}

} // namespace ronny::widgets
