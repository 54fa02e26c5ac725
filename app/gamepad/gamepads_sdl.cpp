// Gamepads through SDL2's game-controller API: SDL knows the layout of
// thousands of controllers (its mapping database), so "the right shoulder
// button" is the same button on each. SDL is polled on the GUI thread
// every 10 ms; it has no window of ours, so it is told to report the
// controllers whatever window has the focus (the station decides what a
// reading may do).
#include "gamepad/gamepads.hpp"

#include <SDL.h>
#include <algorithm>
#include <map>

namespace ronny::gamepad {

namespace {
double sdlAxisToUnit(Sint16 value) { return std::clamp(value / 32767.0, -1.0, 1.0); }

GamepadReading readController(SDL_GameController *controller)
{
    GamepadReading reading;
    reading.stickX = sdlAxisToUnit(SDL_GameControllerGetAxis(controller, SDL_CONTROLLER_AXIS_LEFTX));
    // SDL's y grows downwards; forward is up.
    reading.stickY = -sdlAxisToUnit(SDL_GameControllerGetAxis(controller, SDL_CONTROLLER_AXIS_LEFTY));
    reading.deadMan = SDL_GameControllerGetButton(controller, SDL_CONTROLLER_BUTTON_RIGHTSHOULDER) != 0;
    reading.stop = SDL_GameControllerGetButton(controller, SDL_CONTROLLER_BUTTON_B) != 0;
    return reading;
}
} // namespace

struct Gamepads::Backend {
    bool started = false;
    std::map<int, SDL_GameController *> open; // by instance id

    ~Backend()
    {
        for (const auto &[id, controller] : open) {
            SDL_GameControllerClose(controller);
        }
        if (started) {
            SDL_QuitSubSystem(SDL_INIT_GAMECONTROLLER);
        }
    }
};

Gamepads::Gamepads(QObject *parent) : QObject(parent), backend_(std::make_unique<Backend>()), pollTimer_(this)
{
    SDL_SetHint(SDL_HINT_JOYSTICK_ALLOW_BACKGROUND_EVENTS, "1");
    SDL_SetHint(SDL_HINT_NO_SIGNAL_HANDLERS, "1"); // Ctrl+C stays the station's
    if (SDL_InitSubSystem(SDL_INIT_GAMECONTROLLER) != 0) {
        unavailableReason_ = tr("SDL could not start its gamepad support: %1").arg(QString::fromUtf8(SDL_GetError()));
        return;
    }
    backend_->started = true;
    pollTimer_.setInterval(kPollIntervalMs);
    connect(&pollTimer_, &QTimer::timeout, this, &Gamepads::poll);
    pollTimer_.start();
}

Gamepads::~Gamepads() = default;

void Gamepads::poll()
{
    if (!backend_->started) {
        return;
    }
    bool listChanged = false;
    bool chosenGone = false;
    SDL_Event event;
    // SDL announces the controllers plugged in before it started as added
    // too.
    while (SDL_PollEvent(&event)) {
        if (event.type == SDL_CONTROLLERDEVICEADDED) {
            const int index = event.cdevice.which;
            const int id = SDL_JoystickGetDeviceInstanceID(index);
            if (id < 0 || backend_->open.count(id)) {
                continue;
            }
            if (SDL_GameController *controller = SDL_GameControllerOpen(index)) {
                backend_->open[id] = controller;
                const char *name = SDL_GameControllerName(controller);
                connected_.append({id, name ? QString::fromUtf8(name) : tr("Gamepad %1").arg(id)});
                listChanged = true;
            }
        } else if (event.type == SDL_CONTROLLERDEVICEREMOVED) {
            const int id = event.cdevice.which;
            const auto open = backend_->open.find(id);
            if (open == backend_->open.end()) {
                continue;
            }
            SDL_GameControllerClose(open->second);
            backend_->open.erase(open);
            connected_.erase(std::remove_if(connected_.begin(), connected_.end(),
                                            [id](const GamepadInfo &info) { return info.id == id; }),
                             connected_.end());
            listChanged = true;
            chosenGone = chosenGone || chosen_ == id;
        }
    }
    if (chosenGone) {
        setReading({});
        emit chosenUnplugged();
        setChosen(std::nullopt);
    }
    if (listChanged) {
        emit connectedChanged();
    }
    if (!chosen_ && !connected_.isEmpty()) {
        setChosen(connected_.constFirst().id);
    }
    if (chosen_) {
        setReading(readController(backend_->open.at(*chosen_)));
    }
}

} // namespace ronny::gamepad
