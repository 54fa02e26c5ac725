// Gamepads in a station built without SDL2: none can be read, and the
// window says why and what to do.
#include "gamepad/gamepads.hpp"

namespace ronny::gamepad {

struct Gamepads::Backend {};

Gamepads::Gamepads(QObject *parent) : QObject(parent), backend_(std::make_unique<Backend>()), pollTimer_(this)
{
    unavailableReason_ = tr("this station was built without SDL2; install libsdl2-dev (scripts/install-deps.sh) "
                            "and build it again to drive with a gamepad.");
}

Gamepads::~Gamepads() = default;

void Gamepads::poll() {}

} // namespace ronny::gamepad
