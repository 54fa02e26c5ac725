#include "station/appearance.hpp"

#include <QApplication>
#include <QFont>
#include <QPalette>

#include "widgets/palette_colours.hpp"

namespace ronny::station {

namespace {
// The font and palette the application had before the first change: the
// desktop's, which every later scale is measured from.
struct DesktopDefaults {
    QFont font = QApplication::font();
    QPalette palette = QApplication::palette();
};

const DesktopDefaults &desktopDefaults()
{
    static const DesktopDefaults defaults;
    return defaults;
}

QFont scaledFont(const QFont &font, double scale)
{
    QFont scaled = font;
    if (font.pointSizeF() > 0) {
        scaled.setPointSizeF(font.pointSizeF() * scale);
    } else { // a font given in pixels
        scaled.setPixelSize(qMax(1, qRound(font.pixelSize() * scale)));
    }
    return scaled;
}

QPalette chosenPalette(PaletteChoice choice)
{
    switch (choice) {
    case PaletteChoice::Light:
        return widgets::lightPalette();
    case PaletteChoice::Dark:
        return widgets::darkPalette();
    case PaletteChoice::Desktop:
        break;
    }
    return desktopDefaults().palette;
}
} // namespace

void applyAppearance(const Appearance &appearance)
{
    const DesktopDefaults &defaults = desktopDefaults();
    QApplication::setFont(scaledFont(defaults.font, appearance.fontScale));
    QApplication::setPalette(chosenPalette(appearance.palette));
}

} // namespace ronny::station
