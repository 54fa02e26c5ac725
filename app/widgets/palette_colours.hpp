// Colours derived from the desktop palette, so every panel reads as well on
// a dark theme as on a light one, and the contrast measure that says so.
#ifndef RONNY_WIDGETS_PALETTE_COLOURS_HPP
#define RONNY_WIDGETS_PALETTE_COLOURS_HPP

#include <QColor>
#include <QPainter>
#include <QPalette>
#include <QWidget>

namespace ronny::widgets {

// The light palette of Qt's Fusion style, and a dark one as the common dark
// desktop themes set it (grey windows, near-black fields, light text): for
// --palette and for the tests that check both.
QPalette lightPalette();
QPalette darkPalette();
// True when `palette` draws on a dark base (a dark desktop theme).
bool isDarkPalette(const QPalette &palette);
// `a` moved towards `b` by `share` (0: a, 1: b).
QColor mixedColour(const QColor &a, const QColor &b, double share);
// Text that reports a problem (a refused value, a damaged file): red that
// reads on the palette's window and base colours.
QColor errorTextColour(const QPalette &palette);
// A notice's colours (the banners above the map): its background and text.
struct NoticeColours {
    QColor background;
    QColor text;
};
// Every notice of a problem (a port that cannot open, a lost link, a
// recording that failed) in one colour, red, light or dark with the theme.
NoticeColours problemNoticeColours(const QPalette &palette);
// Good news after a problem (the link is back): green.
NoticeColours goodNewsNoticeColours(const QPalette &palette);
// Gives `widget` (and the labels in it) the colours; buttons keep theirs.
void applyNoticeColours(QWidget &widget, const NoticeColours &colours);
// Driving armed (the keys move the robot): amber, on the map's border and
// the teleop pad's, apart from the focus ring's highlight.
QColor armedColour(const QPalette &palette);
// Fills a frame `width` pixels wide along the inside of `rect`.
void paintFrame(QPainter &painter, const QRect &rect, int width, const QColor &colour);
// The WCAG contrast ratio of two colours, 1 (same) to 21 (black on white).
double contrastRatio(const QColor &a, const QColor &b);

} // namespace ronny::widgets

#endif
