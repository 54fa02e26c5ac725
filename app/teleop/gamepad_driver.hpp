// What a gamepad's readings may do, the dead-man rule:
// - the stick drives only while the dead-man is held and driving is armed
//   (the map or the pad has the focus), and only after the stick has been
//   at rest with the dead-man held: a stick already pushed (or stuck) when
//   the dead-man is pressed, arming comes, or a Stop is pressed does not
//   start the robot until it has been back at the centre;
// - letting go of the dead-man after driving, or the gamepad going away
//   while it drove, asks for the stop at once;
// - the Stop button asks for the stop, always.
// So a gamepad sending nonsense (axes at their limits, buttons flickering)
// drives nothing without the dead-man, and a flickering dead-man with the
// stick pushed drives nothing either.
#ifndef RONNY_TELEOP_GAMEPAD_DRIVER_HPP
#define RONNY_TELEOP_GAMEPAD_DRIVER_HPP

#include <optional>

#include "gamepad/gamepad_reading.hpp"
#include "session/command_frames.hpp"

namespace ronny::teleop {

class GamepadDriver {
public:
    enum class State {
        DeadManReleased, // hold the dead-man to drive
        CentreFirst,     // the dead-man is held, the stick must come back to rest
        Ready,           // push the stick
        Driving,
    };
    struct Step {
        std::optional<session::DriveCommand> drive; // what the gamepad holds now
        bool stop = false;                          // send the robot a stop now
    };

    Step read(const gamepad::GamepadReading &reading, bool armed);
    // The gamepad went away (or another was chosen).
    Step unplugged();
    State state() const;

private:
    bool deadMan_ = false;
    bool stopHeld_ = false;
    bool centred_ = false; // the stick was at rest since the dead-man, arming or a Stop
    bool drove_ = false;   // it drove since the dead-man was pressed
    std::optional<session::DriveCommand> driving_;
};

} // namespace ronny::teleop

#endif
