// The 20 Hz rhythm on the event loop: commands counted over time while the
// command is set, cleared and changed at the rate of a key auto-repeat.
#include <QElapsedTimer>
#include <QTimer>
#include <gtest/gtest.h>
#include <vector>

#include "teleop/command_pacer.hpp"
#include "tests/support/event_loop.hpp"

using ronny::session::DriveCommand;
using ronny::teleop::CommandPacer;

namespace {
struct Sent {
    qint64 atMs;
    DriveCommand command;
};

class PacerTest : public ::testing::Test {
protected:
    void SetUp() override
    {
        clock.start();
        QObject::connect(&pacer, &CommandPacer::commandDue, [this](DriveCommand command) {
            sent.push_back({clock.elapsed(), command});
        });
    }
    CommandPacer pacer;
    QElapsedTimer clock;
    std::vector<Sent> sent;
};
} // namespace

TEST_F(PacerTest, TheFirstGoesOutAtOnceThenEveryFiftyMilliseconds)
{
    pacer.setCommand(DriveCommand::Forward);
    ASSERT_EQ(sent.size(), 1u);
    ronny::test::spin(1000);
    pacer.setCommand(std::nullopt);
    const size_t atRelease = sent.size();
    ronny::test::spin(200);
    // One at once and one per 50 ms: 21 in the second (timers under load may
    // lose a few).
    EXPECT_GE(atRelease, 17u);
    EXPECT_LE(atRelease, 21u);
    EXPECT_EQ(sent.size(), atRelease) << "sent after the command was cleared";
}

TEST_F(PacerTest, AChangeEveryFortyMillisecondsStaysAtTwentyHertz)
{
    // As X11's auto-repeat under Xvfb: cleared and set again at 25 Hz.
    QTimer repeat;
    repeat.setInterval(40);
    QObject::connect(&repeat, &QTimer::timeout, [this] {
        pacer.setCommand(std::nullopt);
        pacer.setCommand(DriveCommand::Backward);
    });
    pacer.setCommand(DriveCommand::Backward);
    repeat.start();
    ronny::test::spin(1000);
    repeat.stop();
    pacer.setCommand(std::nullopt);
    EXPECT_LE(sent.size(), 21u);
    EXPECT_GE(sent.size(), 17u);
    for (size_t i = 1; i < sent.size(); ++i) {
        EXPECT_GE(sent[i].atMs - sent[i - 1].atMs, CommandPacer::kIntervalMs - 5) << "command " << i;
    }
}

TEST_F(PacerTest, ANewDirectionWaitsForItsSlot)
{
    pacer.setCommand(DriveCommand::Forward);
    ronny::test::spin(10);
    pacer.setCommand(DriveCommand::RotateLeft);
    EXPECT_EQ(sent.size(), 1u);
    ASSERT_TRUE(ronny::test::waitUntil([this] { return sent.size() >= 2; }, 200));
    EXPECT_EQ(sent[1].command, DriveCommand::RotateLeft);
    EXPECT_GE(sent[1].atMs - sent[0].atMs, CommandPacer::kIntervalMs - 5);
    pacer.setCommand(std::nullopt);
}

TEST_F(PacerTest, AfterAPauseTheNextCommandGoesOutAtOnce)
{
    pacer.setCommand(DriveCommand::Forward);
    pacer.setCommand(std::nullopt);
    ronny::test::spin(150);
    pacer.setCommand(DriveCommand::Backward);
    ASSERT_EQ(sent.size(), 2u);
    EXPECT_EQ(sent[1].command, DriveCommand::Backward);
    pacer.setCommand(std::nullopt);
}
