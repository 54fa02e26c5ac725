// A gamepad that is not there: SDL's virtual joystick with the standard
// game-controller layout, plugged in, moved and unplugged by a test, seen
// by the station as any controller SDL knows (tests/gamepad,
// tests/station). Needs SDL2 2.0.14 or later at build time.
#ifndef RONNY_TESTS_SUPPORT_VIRTUAL_GAMEPAD_HPP
#define RONNY_TESTS_SUPPORT_VIRTUAL_GAMEPAD_HPP

#include <string>

struct _SDL_Joystick; // SDL's SDL_Joystick

namespace ronny::test {

class VirtualGamepad {
public:
    // Plugs it in, named `name` where SDL can name virtual joysticks.
    explicit VirtualGamepad(const std::string &name = "Ronny test pad");
    ~VirtualGamepad();
    VirtualGamepad(const VirtualGamepad &) = delete;
    VirtualGamepad &operator=(const VirtualGamepad &) = delete;

    bool isPlugged() const { return joystick_ != nullptr; }
    // The name SDL gives it.
    std::string name() const;

    // The left stick: x to the right, y forward, each -1 to 1.
    void setStick(double x, double yForward);
    // Raw values as SDL's axes carry them (-32768 to 32767), any axis.
    void setRawAxis(int axis, int value);
    void setDeadMan(bool held);
    void setStopButton(bool held);
    void setButton(int button, bool held);
    void unplug();

private:
    ::_SDL_Joystick *joystick_ = nullptr;
    int instanceId_ = -1;
};

} // namespace ronny::test

#endif
