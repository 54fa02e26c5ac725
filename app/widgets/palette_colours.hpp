// Colours derived from the desktop palette, so every panel reads as well on
// a dark theme as on a light one, and the contrast measure that says so.
#ifndef RONNY_WIDGETS_PALETTE_COLOURS_HPP
#define RONNY_WIDGETS_PALETTE_COLOURS_HPP

#include <QColor>
#include <QPalette>

namespace ronny::widgets {

// True when `palette` draws on a dark base (a dark desktop theme).
bool isDarkPalette(const QPalette &palette);
// `a` moved towards `b` by `share` (0: a, 1: b).
QColor mixedColour(const QColor &a, const QColor &b, double share);
// Text that reports a problem (a refused value, a damaged file): red that
// reads on the palette's window and base colours.
QColor errorTextColour(const QPalette &palette);
// The WCAG contrast ratio of two colours, 1 (same) to 21 (black on white).
double contrastRatio(const QColor &a, const QColor &b);

} // namespace ronny::widgets

#endif
