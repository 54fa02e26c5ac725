// A heading in words, as the sensor panel and the map's marker show it:
// "90° (west)", degrees counter-clockwise from the map's north (as the
// odometry turns) and the nearest of the eight compass points.
#ifndef RONNY_WIDGETS_HEADING_TEXT_HPP
#define RONNY_WIDGETS_HEADING_TEXT_HPP

#include <QString>

namespace ronny::widgets {

QString headingText(double degrees);

} // namespace ronny::widgets

#endif
