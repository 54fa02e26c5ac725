// The words of the report page, from a mission::Report: the headline (the
// outcome and the score), the line about the recording, the figures beside
// the map, the events, and the footer (versions, damage). Apart from the
// drawing, so that what the page says can be checked as text.
#ifndef RONNY_REPORT_PAGE_PAGE_TEXTS_HPP
#define RONNY_REPORT_PAGE_PAGE_TEXTS_HPP

#include <QString>
#include <QStringList>
#include <optional>
#include <vector>

#include "mission/report.hpp"

namespace ronny::report_page {

// "completed: score 123.4 s", "incomplete: the recording ends during the
// mission (score 900 s)", "No mission in this recording".
QString headlineText(const mission::Report &report);
// The file, the link and dialect, when it began.
QString recordingText(const mission::Report &report);
// The figures: times, score, goal, supplies, squares, distance,
// collisions, suspect frames, regulator settings and wall following.
QStringList figureTexts(const mission::Report &report);
// "12.3 s  goal found at (3,16)" for each event, in time order, with its kind
// (its colour on the page).
struct EventLine {
    mission::EventKind kind;
    QString text;
};
std::vector<EventLine> eventLines(const mission::Report &report);
// The versions, and where the recording is damaged or could not be read.
QStringList footerTexts(const mission::Report &report);
// "12.3 s", "-" when not known.
QString pageSeconds(std::optional<double> seconds);

} // namespace ronny::report_page

#endif
