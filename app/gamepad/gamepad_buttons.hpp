// Which controls of a gamepad drive, by SDL's game-controller layout (the
// same place on every controller SDL knows, whatever its own labels): the
// left stick steers, the right shoulder button is the dead-man, the east
// face button stops. The names are what the window shows.
#ifndef RONNY_GAMEPAD_GAMEPAD_BUTTONS_HPP
#define RONNY_GAMEPAD_GAMEPAD_BUTTONS_HPP

#include <QString>

namespace ronny::gamepad {

// "the right shoulder button (RB, R1, R)"
QString deadManName();
// "the right face button (B, circle, A)"
QString stopButtonName();

} // namespace ronny::gamepad

#endif
