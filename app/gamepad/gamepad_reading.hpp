// What one gamepad holds now, in the terms manual driving needs: the left
// stick (x right, y forward, each -1 to 1), the dead-man and the Stop
// button (gamepad_buttons.hpp says which they are).
#ifndef RONNY_GAMEPAD_GAMEPAD_READING_HPP
#define RONNY_GAMEPAD_GAMEPAD_READING_HPP

namespace ronny::gamepad {

struct GamepadReading {
    double stickX = 0;
    double stickY = 0;
    bool deadMan = false;
    bool stop = false;

    friend bool operator==(const GamepadReading &a, const GamepadReading &b)
    {
        return a.stickX == b.stickX && a.stickY == b.stickY && a.deadMan == b.deadMan && a.stop == b.stop;
    }
    friend bool operator!=(const GamepadReading &a, const GamepadReading &b) { return !(a == b); }
};

} // namespace ronny::gamepad

#endif
