// The mission in words and figures, one way everywhere: the window's mission
// strip and event list and the mission report (PNG, PDF) say the same thing
// the same way.
#ifndef RONNY_WIDGETS_MISSION_TEXTS_HPP
#define RONNY_WIDGETS_MISSION_TEXTS_HPP

#include <QString>
#include <cstdint>
#include <optional>

#include "mission/mission_tracker.hpp"
#include "widgets/clock_text.hpp"

namespace ronny::widgets {

// A mission's clock (clock_text.hpp) at `seconds`; "-" when unknown.
QString clockText(std::optional<double> seconds);
// "41.2 s", "41.2 s so far" while it runs, "-" when it has not begun.
QString durationText(std::optional<double> seconds, bool running = false);
// "searching", "searching (inferred)", "no mission yet".
QString phaseWords(const mission::MissionStatus &status);
QString phaseWords(mission::Phase phase, mission::PhaseSource source);
// The competition's score as the rules count it: "77.2 s" once both times
// are known, "900 s (aborted)", "900 s (over 5 min)", "900 s (not delivered)";
// "-" while the mission is under way.
QString scoreText(const mission::MissionStatus &status);
QString scoreText(const mission::Score &score, mission::MissionResult result);
// The strip's score: while the mission runs the score if it ended now
// (MissionStatus::scoreSoFarS), "77.2 s so far"; once it ended, scoreText;
// "-" before the start button.
QString runningScoreText(const mission::MissionStatus &status);
// What the score is made of, for a tooltip and the report: "mapping 41.2 s
// + 3 x rescue 12.0 s + penalties 0 s - bonus 30 s".
QString scoreBreakdown(const mission::Score &score, std::optional<double> mappingS, std::optional<double> rescueS);
// "12 of 29" squares explored of the maze's drivable ones (or "12" when the
// maze is not known).
QString squaresText(int explored, std::optional<int> drivable);
// "yes" / "no".
QString yesNo(bool value);
// The supplies: "delivered", "picked up", "left outside the goal", "no".
QString suppliesText(const mission::MissionStatus &status);
// "completed", "over the time limit", "finished without a delivery",
// "aborted", "incomplete" (a session that ends with the mission running).
QString resultWords(mission::MissionResult result);

} // namespace ronny::widgets

#endif
