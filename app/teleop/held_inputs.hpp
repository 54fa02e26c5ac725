// The inputs held now and which one drives.
//
// Rules:
// - the input pressed last drives; releasing it hands back to the one held
//   before it, of the same source;
// - a press from another source (the gamepad while a key is held, a key
//   while the gamepad drives) is the last to act: what the other source
//   holds is ignored until it is released and pressed again, so the two
//   never fight;
// - after a Stop (ignoreHeld) every input still held is ignored until it is
//   released and pressed again: a key held through the Stop does not drive
//   on;
// - a release followed within kRepeatPairMs by a press of the same input is
//   the platform's key auto-repeat (X11 sends a release and a press for
//   each repeat, and Qt does not always mark them), not a person: the input
//   is held on as it was, ignored or not.
#ifndef RONNY_TELEOP_HELD_INPUTS_HPP
#define RONNY_TELEOP_HELD_INPUTS_HPP

#include <cstdint>
#include <optional>
#include <vector>

#include "session/command_frames.hpp"
#include "teleop/drive_input.hpp"

namespace ronny::teleop {

class HeldInputs {
public:
    // No person releases and presses a key again this fast; an auto-repeat's
    // release and press come together.
    static constexpr int64_t kRepeatPairMs = 30;

    // `input` pressed at `nowMs`; for an input already held, its command now
    // (a stick that moved), in its place.
    void press(DriveInput input, session::DriveCommand command, int64_t nowMs);
    void release(DriveInput input, int64_t nowMs);
    // Forgets every input, as if all were released long ago.
    void releaseAll();
    // Every input held now is ignored until released and pressed again.
    void ignoreHeld();

    std::optional<session::DriveCommand> active() const;
    std::optional<DriveSource> activeSource() const;
    bool isHeld(DriveInput input) const;
    bool isIgnored(DriveInput input) const;
    bool anyHeld() const { return !held_.empty(); }

private:
    struct Held {
        DriveInput input;
        session::DriveCommand command;
        bool ignored;
    };
    struct Released {
        Held held;
        int64_t atMs;
        size_t place;
    };

    const Held *driving() const;
    std::vector<Held>::iterator find(DriveInput input);
    std::optional<Released> takeRecentRelease(DriveInput input, int64_t nowMs);

    std::vector<Held> held_;       // in order of pressing
    std::vector<Released> recent_; // releases of the last kRepeatPairMs, one per input
};

} // namespace ronny::teleop

#endif
