// What a user may choose for the application's look on the command line
// (--font-scale 1.25, --palette dark), apart from applying it: the command
// line is read with Qt Core alone (and fuzzed so), station/appearance.hpp
// applies the choice to the application.
#ifndef RONNY_STATION_APPEARANCE_CHOICE_HPP
#define RONNY_STATION_APPEARANCE_CHOICE_HPP

#include <QString>
#include <optional>

namespace ronny::station {

enum class PaletteChoice { Desktop, Light, Dark };

struct Appearance {
    double fontScale = 1.0; // times the application's default font
    PaletteChoice palette = PaletteChoice::Desktop;
};

// Font scales a window can still be laid out with.
constexpr double kSmallestFontScale = 0.5;
constexpr double kLargestFontScale = 3.0;

// "desktop", "light" or "dark"; nothing for another name.
std::optional<PaletteChoice> paletteChoiceNamed(const QString &name);

} // namespace ronny::station

#endif
