// The rules of held inputs, with the times given: the sequences a person
// and the platform's key auto-repeat make.
#include <gtest/gtest.h>

#include "teleop/held_inputs.hpp"

using ronny::session::DriveCommand;
using namespace ronny::teleop;

namespace {
const DriveInput keyW{DriveSource::Keyboard, 'W'};
const DriveInput keyS{DriveSource::Keyboard, 'S'};
const DriveInput keyD{DriveSource::Keyboard, 'D'};
const DriveInput stick{DriveSource::Gamepad, 0};
const DriveInput padForward{DriveSource::Pad, static_cast<int>(DriveCommand::Forward)};

// X11's auto-repeat of a held key: a release and a press at once, every
// `periodMs` from `fromMs` for `count` repeats.
int64_t autoRepeat(HeldInputs &held, DriveInput key, DriveCommand command, int64_t fromMs, int count,
                   int periodMs = 40)
{
    int64_t t = fromMs;
    for (int i = 0; i < count; ++i, t += periodMs) {
        held.release(key, t);
        held.press(key, command, t + 1);
    }
    return t;
}
} // namespace

TEST(HeldInputs, LastPressedDrivesAndReleaseHandsBack)
{
    HeldInputs held;
    EXPECT_FALSE(held.active());
    held.press(keyW, DriveCommand::Forward, 0);
    held.press(keyD, DriveCommand::RotateRight, 100);
    EXPECT_EQ(held.active(), DriveCommand::RotateRight);
    held.release(keyD, 200);
    EXPECT_EQ(held.active(), DriveCommand::Forward);
    held.release(keyW, 300);
    EXPECT_FALSE(held.active());
}

TEST(HeldInputs, AKeyHeldThroughAStopIsIgnoredUntilPressedAgain)
{
    HeldInputs held;
    held.press(keyS, DriveCommand::Backward, 0);
    const int64_t stoppedAt = autoRepeat(held, keyS, DriveCommand::Backward, 500, 5);
    EXPECT_EQ(held.active(), DriveCommand::Backward);
    held.ignoreHeld();
    EXPECT_FALSE(held.active());
    // The platform goes on repeating the key: 17 release-press pairs (the
    // count the issue saw) do not bring it back.
    const int64_t releasedAt = autoRepeat(held, keyS, DriveCommand::Backward, stoppedAt + 40, 17);
    EXPECT_FALSE(held.active());
    EXPECT_TRUE(held.isIgnored(keyS));
    // Released by the person (no press follows at once), pressed again.
    held.release(keyS, releasedAt);
    EXPECT_FALSE(held.isHeld(keyS));
    held.press(keyS, DriveCommand::Backward, releasedAt + 120);
    EXPECT_EQ(held.active(), DriveCommand::Backward);
}

TEST(HeldInputs, ARepeatPairAcrossTheStopStaysIgnored)
{
    HeldInputs held;
    held.press(keyW, DriveCommand::Forward, 0);
    held.release(keyW, 1000); // the repeat's release ...
    held.ignoreHeld();        // ... the Stop between ...
    held.press(keyW, DriveCommand::Forward, 1001); // ... and its press
    EXPECT_FALSE(held.active());
}

TEST(HeldInputs, APressLaterThanARepeatPairIsAPerson)
{
    HeldInputs held;
    held.press(keyW, DriveCommand::Forward, 0);
    held.ignoreHeld();
    held.release(keyW, 100);
    held.press(keyW, DriveCommand::Forward, 100 + HeldInputs::kRepeatPairMs + 1);
    EXPECT_EQ(held.active(), DriveCommand::Forward);
}

TEST(HeldInputs, ARepeatedKeyKeepsItsPlaceBehindTheLastPressed)
{
    HeldInputs held;
    held.press(keyW, DriveCommand::Forward, 0);
    held.press(keyD, DriveCommand::RotateRight, 50);
    autoRepeat(held, keyW, DriveCommand::Forward, 600, 3);
    EXPECT_EQ(held.active(), DriveCommand::RotateRight);
}

TEST(HeldInputs, AnotherSourceTakesOverAndTheFirstIsIgnoredUntilReleased)
{
    HeldInputs held;
    held.press(keyW, DriveCommand::Forward, 0);
    held.press(stick, DriveCommand::ForwardLeft, 100);
    EXPECT_EQ(held.active(), DriveCommand::ForwardLeft);
    EXPECT_EQ(held.activeSource(), DriveSource::Gamepad);
    // The stick let go: the key still held does not drive again ...
    held.release(stick, 200);
    EXPECT_FALSE(held.active());
    autoRepeat(held, keyW, DriveCommand::Forward, 240, 4);
    EXPECT_FALSE(held.active());
    // ... until pressed again; then the stick is the one ignored.
    held.release(keyW, 500);
    held.press(stick, DriveCommand::Forward, 520);
    held.press(keyW, DriveCommand::Forward, 600);
    EXPECT_EQ(held.activeSource(), DriveSource::Keyboard);
    held.press(stick, DriveCommand::Backward, 650); // the stick moves, still held
    EXPECT_EQ(held.active(), DriveCommand::Forward);
    EXPECT_TRUE(held.isIgnored(stick));
}

TEST(HeldInputs, AHeldStickThatMovesChangesTheCommandInItsPlace)
{
    HeldInputs held;
    held.press(stick, DriveCommand::Forward, 0);
    held.press(stick, DriveCommand::ForwardRight, 10);
    EXPECT_EQ(held.active(), DriveCommand::ForwardRight);
}

TEST(HeldInputs, PadAndKeysAreSourcesApart)
{
    HeldInputs held;
    held.press(padForward, DriveCommand::Forward, 0);
    held.press(keyS, DriveCommand::Backward, 10);
    EXPECT_TRUE(held.isIgnored(padForward));
    held.release(keyS, 100);
    EXPECT_FALSE(held.active());
}

TEST(HeldInputs, ReleaseAllForgetsEvenTheRecentReleases)
{
    HeldInputs held;
    held.press(keyW, DriveCommand::Forward, 0);
    held.ignoreHeld();
    held.release(keyW, 10);
    held.releaseAll();
    held.press(keyW, DriveCommand::Forward, 11);
    EXPECT_EQ(held.active(), DriveCommand::Forward);
}

TEST(HeldInputs, ReleasesOfInputsNeverHeldChangeNothing)
{
    HeldInputs held;
    held.release(keyW, 0);
    held.press(keyW, DriveCommand::Forward, 1);
    EXPECT_EQ(held.active(), DriveCommand::Forward);
}
