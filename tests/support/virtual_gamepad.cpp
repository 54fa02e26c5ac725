#include "tests/support/virtual_gamepad.hpp"

#include <SDL.h>
#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace ronny::test {

namespace {
Sint16 unitToSdlAxis(double value) { return static_cast<Sint16>(std::lround(std::clamp(value, -1.0, 1.0) * 32767)); }

int deviceIndexOf(int instanceId)
{
    for (int index = 0; index < SDL_NumJoysticks(); ++index) {
        if (SDL_JoystickGetDeviceInstanceID(index) == instanceId) {
            return index;
        }
    }
    return -1;
}
} // namespace

VirtualGamepad::VirtualGamepad(const std::string &name)
{
    // Its own reference on SDL's game-controller part: the station's may
    // come and go while the pad is plugged.
    if (SDL_InitSubSystem(SDL_INIT_GAMECONTROLLER) != 0) {
        throw std::runtime_error(std::string("SDL could not start: ") + SDL_GetError());
    }
#if SDL_VERSION_ATLEAST(2, 24, 0)
    SDL_VirtualJoystickDesc description{};
    description.version = SDL_VIRTUAL_JOYSTICK_DESC_VERSION;
    description.type = SDL_JOYSTICK_TYPE_GAMECONTROLLER;
    description.naxes = SDL_CONTROLLER_AXIS_MAX;
    description.nbuttons = SDL_CONTROLLER_BUTTON_MAX;
    description.name = name.c_str();
    const int index = SDL_JoystickAttachVirtualEx(&description);
#else
    (void)name;
    const int index =
        SDL_JoystickAttachVirtual(SDL_JOYSTICK_TYPE_GAMECONTROLLER, SDL_CONTROLLER_AXIS_MAX, SDL_CONTROLLER_BUTTON_MAX, 0);
#endif
    if (index < 0 || !(joystick_ = SDL_JoystickOpen(index))) {
        throw std::runtime_error(std::string("no virtual joystick: ") + SDL_GetError());
    }
    instanceId_ = SDL_JoystickInstanceID(joystick_);
    // Triggers rest at their low end.
    setRawAxis(SDL_CONTROLLER_AXIS_TRIGGERLEFT, -32768);
    setRawAxis(SDL_CONTROLLER_AXIS_TRIGGERRIGHT, -32768);
}

VirtualGamepad::~VirtualGamepad()
{
    unplug();
    SDL_QuitSubSystem(SDL_INIT_GAMECONTROLLER);
}

std::string VirtualGamepad::name() const
{
    const char *name = joystick_ ? SDL_JoystickName(joystick_) : nullptr;
    return name ? name : "";
}

void VirtualGamepad::setStick(double x, double yForward)
{
    setRawAxis(SDL_CONTROLLER_AXIS_LEFTX, unitToSdlAxis(x));
    setRawAxis(SDL_CONTROLLER_AXIS_LEFTY, unitToSdlAxis(-yForward));
}

void VirtualGamepad::setRawAxis(int axis, int value)
{
    if (joystick_) {
        SDL_JoystickSetVirtualAxis(joystick_, axis, static_cast<Sint16>(std::clamp(value, -32768, 32767)));
    }
}

void VirtualGamepad::setButton(int button, bool held)
{
    if (joystick_) {
        SDL_JoystickSetVirtualButton(joystick_, button, held ? 1 : 0);
    }
}

void VirtualGamepad::setDeadMan(bool held) { setButton(SDL_CONTROLLER_BUTTON_RIGHTSHOULDER, held); }

void VirtualGamepad::setStopButton(bool held) { setButton(SDL_CONTROLLER_BUTTON_B, held); }

void VirtualGamepad::unplug()
{
    if (!joystick_) {
        return;
    }
    SDL_JoystickClose(joystick_);
    joystick_ = nullptr;
    const int index = deviceIndexOf(instanceId_);
    if (index >= 0) {
        SDL_JoystickDetachVirtual(index);
    }
}

} // namespace ronny::test
