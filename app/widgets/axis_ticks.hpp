// Tick positions and labels for a plot axis: steps of 1, 2 or 5 times a
// power of ten (seconds, minutes or millimetres read at a glance), at most
// a given number of them in the range.
#ifndef RONNY_WIDGETS_AXIS_TICKS_HPP
#define RONNY_WIDGETS_AXIS_TICKS_HPP

#include <QString>
#include <vector>

namespace ronny::widgets {

// The smallest step of 1, 2 or 5 x 10^n that puts at most `maxTicks` ticks
// in a range `span` long (span > 0, maxTicks >= 1).
double niceStep(double span, int maxTicks);
// The multiples of `step` inside [from, to].
std::vector<double> ticksIn(double from, double to, double step);
// A time label: seconds with as many decimals as the step needs ("12.5 s"),
// or minutes and seconds ("2:30") once the step is a minute or more.
QString timeTickLabel(double seconds, double step);

} // namespace ronny::widgets

#endif
