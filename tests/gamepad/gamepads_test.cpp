// The gamepads connected now, with SDL's virtual joystick as the gamepad:
// plugged in while the list runs, named, read, unplugged. Without SDL2 at
// build time the list says why, and the virtual-joystick tests say they
// could not run.
#include <QSignalSpy>
#include <gtest/gtest.h>

#include "gamepad/gamepads.hpp"
#include "tests/support/event_loop.hpp"
#if RONNY_TEST_HAVE_SDL2
#include "tests/support/virtual_gamepad.hpp"
#endif

using namespace ronny::gamepad;
using namespace ronny::test;

#if RONNY_TEST_HAVE_SDL2

namespace {
bool listed(const Gamepads &gamepads, const QString &name)
{
    for (const GamepadInfo &info : gamepads.connected()) {
        if (info.name == name) {
            return true;
        }
    }
    return false;
}
} // namespace

TEST(Gamepads, AvailableWithSdl)
{
    Gamepads gamepads;
    EXPECT_TRUE(gamepads.unavailableReason().isEmpty()) << gamepads.unavailableReason().toStdString();
}

TEST(Gamepads, PluggedWhileRunningListedByNameAndChosen)
{
    Gamepads gamepads;
    QSignalSpy changed(&gamepads, &Gamepads::connectedChanged);
    spin(50);
    ASSERT_TRUE(gamepads.connected().isEmpty()) << "a real gamepad on this machine";
    VirtualGamepad first("Ronny test pad one");
    ASSERT_TRUE(waitUntil([&] { return listed(gamepads, QStringLiteral("Ronny test pad one")); }, 1000));
    EXPECT_GE(changed.count(), 1);
    ASSERT_TRUE(gamepads.chosen());
    EXPECT_EQ(*gamepads.chosen(), gamepads.connected().constFirst().id);
    VirtualGamepad second("Ronny test pad two");
    ASSERT_TRUE(waitUntil([&] { return gamepads.connected().size() == 2; }, 1000));
    EXPECT_TRUE(listed(gamepads, QStringLiteral("Ronny test pad two")));
    // The first stays chosen.
    EXPECT_EQ(*gamepads.chosen(), gamepads.connected().constFirst().id);
}

TEST(Gamepads, TheReadingFollowsTheStickAndTheButtons)
{
    Gamepads gamepads;
    VirtualGamepad pad;
    ASSERT_TRUE(waitUntil([&] { return gamepads.chosen().has_value(); }, 1000));
    pad.setStick(0.5, 1);
    pad.setDeadMan(true);
    ASSERT_TRUE(waitUntil([&] { return gamepads.reading().deadMan; }, 1000));
    EXPECT_NEAR(gamepads.reading().stickX, 0.5, 0.001);
    EXPECT_NEAR(gamepads.reading().stickY, 1.0, 0.001);
    EXPECT_FALSE(gamepads.reading().stop);
    pad.setStopButton(true);
    pad.setDeadMan(false);
    // SDL's lowest value is one beyond the highest: still the edge.
    pad.setRawAxis(1, -32768);
    ASSERT_TRUE(waitUntil([&] { return gamepads.reading().stop; }, 1000));
    EXPECT_FALSE(gamepads.reading().deadMan);
    EXPECT_DOUBLE_EQ(gamepads.reading().stickY, 1.0);
}

TEST(Gamepads, UnpluggingTheChosenSaysSoAndChoosesTheNext)
{
    Gamepads gamepads;
    QSignalSpy unplugged(&gamepads, &Gamepads::chosenUnplugged);
    VirtualGamepad first("Ronny test pad one");
    ASSERT_TRUE(waitUntil([&] { return gamepads.connected().size() == 1; }, 1000));
    VirtualGamepad second("Ronny test pad two");
    ASSERT_TRUE(waitUntil([&] { return gamepads.connected().size() == 2; }, 1000));
    first.setDeadMan(true);
    ASSERT_TRUE(waitUntil([&] { return gamepads.reading().deadMan; }, 1000));
    first.unplug();
    ASSERT_TRUE(waitUntil([&] { return unplugged.count() == 1; }, 1000));
    EXPECT_FALSE(gamepads.reading().deadMan);
    ASSERT_EQ(gamepads.connected().size(), 1);
    EXPECT_EQ(gamepads.connected().constFirst().name, QStringLiteral("Ronny test pad two"));
    ASSERT_TRUE(waitUntil([&] { return gamepads.chosen() == gamepads.connected().constFirst().id; }, 1000));
    second.unplug();
    ASSERT_TRUE(waitUntil([&] { return gamepads.connected().isEmpty(); }, 1000));
    EXPECT_FALSE(gamepads.chosen());
}

TEST(Gamepads, ChoosingAnotherStartsWithNothingHeld)
{
    Gamepads gamepads;
    VirtualGamepad first("Ronny test pad one");
    VirtualGamepad second("Ronny test pad two");
    ASSERT_TRUE(waitUntil([&] { return gamepads.connected().size() == 2; }, 1000));
    first.setDeadMan(true);
    ASSERT_TRUE(waitUntil([&] { return gamepads.reading().deadMan; }, 1000));
    gamepads.choose(gamepads.connected().at(1).id);
    EXPECT_FALSE(gamepads.reading().deadMan);
    spin(50);
    EXPECT_FALSE(gamepads.reading().deadMan) << "the second's reading, not the first's";
    second.setDeadMan(true);
    EXPECT_TRUE(waitUntil([&] { return gamepads.reading().deadMan; }, 1000));
}

#else

TEST(Gamepads, WithoutSdlTheReasonNamesThePackage)
{
    Gamepads gamepads;
    EXPECT_TRUE(gamepads.unavailableReason().contains(QStringLiteral("libsdl2-dev")));
    EXPECT_TRUE(gamepads.connected().isEmpty());
}

TEST(Gamepads, VirtualJoystickTests)
{
    GTEST_SKIP() << "built without SDL2 2.0.14 or later (libsdl2-dev): the virtual-joystick tests of the "
                    "gamepads cannot run";
}

#endif
