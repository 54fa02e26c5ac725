#include "teleop/held_inputs.hpp"

#include <algorithm>

namespace ronny::teleop {

std::vector<HeldInputs::Held>::iterator HeldInputs::find(DriveInput input)
{
    return std::find_if(held_.begin(), held_.end(), [input](const Held &held) { return held.input == input; });
}

std::optional<HeldInputs::Released> HeldInputs::takeRecentRelease(DriveInput input, int64_t nowMs)
{
    std::optional<Released> found;
    recent_.erase(std::remove_if(recent_.begin(), recent_.end(),
                                 [&](const Released &released) {
                                     const bool recent = nowMs - released.atMs <= kRepeatPairMs;
                                     if (recent && released.held.input == input) {
                                         found = released;
                                         return true;
                                     }
                                     return !recent;
                                 }),
                  recent_.end());
    return found;
}

void HeldInputs::press(DriveInput input, session::DriveCommand command, int64_t nowMs)
{
    if (const auto held = find(input); held != held_.end()) {
        held->command = command;
        return;
    }
    if (const auto repeat = takeRecentRelease(input, nowMs)) {
        Held again = repeat->held;
        again.command = command;
        held_.insert(held_.begin() + static_cast<std::ptrdiff_t>(std::min(repeat->place, held_.size())), again);
        return;
    }
    for (Held &held : held_) {
        if (held.input.source != input.source) {
            held.ignored = true;
        }
    }
    held_.push_back({input, command, false});
}

void HeldInputs::release(DriveInput input, int64_t nowMs)
{
    const auto held = find(input);
    if (held == held_.end()) {
        return;
    }
    takeRecentRelease(input, nowMs); // drops the stale ones, and this input's older release
    recent_.push_back({*held, nowMs, static_cast<size_t>(held - held_.begin())});
    held_.erase(held);
}

void HeldInputs::releaseAll()
{
    held_.clear();
    recent_.clear();
}

void HeldInputs::ignoreHeld()
{
    for (Held &held : held_) {
        held.ignored = true;
    }
    // A repeat's release just before the Stop and its press just after are
    // still the key held through it.
    for (Released &released : recent_) {
        released.held.ignored = true;
    }
}

const HeldInputs::Held *HeldInputs::driving() const
{
    for (auto held = held_.rbegin(); held != held_.rend(); ++held) {
        if (!held->ignored) {
            return &*held;
        }
    }
    return nullptr;
}

std::optional<session::DriveCommand> HeldInputs::active() const
{
    if (const Held *held = driving()) {
        return held->command;
    }
    return std::nullopt;
}

std::optional<DriveSource> HeldInputs::activeSource() const
{
    if (const Held *held = driving()) {
        return held->input.source;
    }
    return std::nullopt;
}

bool HeldInputs::isHeld(DriveInput input) const
{
    return std::any_of(held_.begin(), held_.end(), [input](const Held &held) { return held.input == input; });
}

bool HeldInputs::isIgnored(DriveInput input) const
{
    return std::any_of(held_.begin(), held_.end(),
                       [input](const Held &held) { return held.input == input && held.ignored; });
}

} // namespace ronny::teleop
