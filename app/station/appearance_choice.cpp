#include "station/appearance_choice.hpp"

namespace ronny::station {

std::optional<PaletteChoice> paletteChoiceNamed(const QString &name)
{
    if (name == QLatin1String("desktop")) {
        return PaletteChoice::Desktop;
    }
    if (name == QLatin1String("light")) {
        return PaletteChoice::Light;
    }
    if (name == QLatin1String("dark")) {
        return PaletteChoice::Dark;
    }
    return std::nullopt;
}

} // namespace ronny::station
