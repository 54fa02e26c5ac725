// The application's font size and palette, as a user may choose them on the
// command line (--font-scale 1.25, --palette dark) when the desktop's own
// setting is not what they want, and as the tests and the screenshots set
// them to check the window with a larger font and a dark theme.
#ifndef RONNY_STATION_APPEARANCE_HPP
#define RONNY_STATION_APPEARANCE_HPP

#include "station/appearance_choice.hpp"

namespace ronny::station {

// Sets the application's font and palette; call it before the window is
// made (widgets made later take both). The default font is the one the
// application started with, so applying twice does not scale twice.
void applyAppearance(const Appearance &appearance);

} // namespace ronny::station

#endif
