// The colours of the mission's events and phases, one set for the window
// (the event list, the replay bar's marks) and the mission report, chosen
// to read on a light and on a dark background alike.
#ifndef RONNY_REPORT_PAGE_MISSION_COLOURS_HPP
#define RONNY_REPORT_PAGE_MISSION_COLOURS_HPP

#include <QColor>

#include "mission/phase.hpp"
#include "mission/timeline.hpp"

namespace ronny::report_page {

QColor eventColour(mission::EventKind kind);
QColor phaseColour(mission::Phase phase);

} // namespace ronny::report_page

#endif
