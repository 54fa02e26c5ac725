// One thing a person holds to drive: a key, a button of the on-screen pad,
// a gamepad's stick. The source says which kind, the id which one of it (a
// key code, a pad button's command, a gamepad's SDL instance).
#ifndef RONNY_TELEOP_DRIVE_INPUT_HPP
#define RONNY_TELEOP_DRIVE_INPUT_HPP

namespace ronny::teleop {

enum class DriveSource { Keyboard, Pad, Gamepad };

struct DriveInput {
    DriveSource source;
    int id;

    friend bool operator==(const DriveInput &a, const DriveInput &b) { return a.source == b.source && a.id == b.id; }
    friend bool operator!=(const DriveInput &a, const DriveInput &b) { return !(a == b); }
};

} // namespace ronny::teleop

#endif
