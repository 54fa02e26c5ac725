// The link's health and sessions over a real pseudo-terminal: live while
// bytes come, quiet after half a second of silence, lost with the real
// cause when the peer is yanked, back in the same session when it returns;
// a new opening starts a new, empty session.
#include <gtest/gtest.h>

#include "session/session.hpp"
#include "tests/support/event_loop.hpp"
#include "tests/support/pty_pair.hpp"
#include "tests/support/robot_frames.hpp"
#include "tests/support/stable_port_name.hpp"
#include "tests/support/timed_events.hpp"

using namespace ronny::link;
using namespace ronny::session;
using namespace ronny::model;
using namespace ronny::test;

namespace {
const uint16_t kMm[RONNY_IR_COUNT] = {100, 110, 120, 130, 400};

bool linkIs(const Session &session, LinkState state)
{
    return session.link() && session.link()->state() == state;
}
} // namespace

TEST(LinkHealthOverPty, LiveQuietLostWithTheRealCauseAndBackInTheSameSession)
{
    StablePortName port;
    auto robot = std::make_unique<PtyPair>();
    port.pointAt(robot->slavePath());
    Session session;
    QString lastText;
    QObject::connect(&session, &Session::stateChanged, [&](LinkState, const QString &text) { lastText = text; });
    session.openSerial(port.path(), 115200);
    ASSERT_TRUE(waitUntil([&] { return linkIs(session, LinkState::Open); }));
    const LinkHealth &health = session.models().health();
    EXPECT_EQ(health.health(), Health::Live);

    robot->write(squareFrame(16, 16) + relayFrame(kMm));
    ASSERT_TRUE(waitUntil([&] { return session.models().robot().distances().has_value(); }));
    EXPECT_EQ(health.health(), Health::Live);
    ASSERT_TRUE(waitUntil([&] { return health.health() == Health::Quiet; }, 2000));
    EXPECT_GT(*health.ageMs(), LinkHealth::kQuietAfterMs);
    robot->write(relayFrame(kMm));
    ASSERT_TRUE(waitUntil([&] { return health.health() == Health::Live; }));

    // Yanked: the device node goes with the peer.
    robot->close();
    port.remove();
    ASSERT_TRUE(waitUntil([&] { return health.health() == Health::Lost; }, 3000));
    EXPECT_TRUE(lastText.contains(QStringLiteral("the device disappeared"))) << lastText.toStdString();
    EXPECT_FALSE(lastText.contains(QStringLiteral("File exists"))) << lastText.toStdString();
    EXPECT_FALSE(lastText.contains(QStringLiteral("ioctl"))) << lastText.toStdString();
    EXPECT_EQ(health.outages(), 1);

    auto newRobot = std::make_unique<PtyPair>();
    port.pointAt(newRobot->slavePath());
    ASSERT_TRUE(waitUntil([&] { return linkIs(session, LinkState::Open); }, 6000));
    EXPECT_EQ(health.health(), Health::Quiet); // nothing new yet
    newRobot->write(wallFrame(16, 15));
    ASSERT_TRUE(waitUntil([&] { return health.health() == Health::Live; }));
    // The same session: what came before the loss is still there.
    EXPECT_EQ(session.models().map().cell(QPoint(16, 16)), CellState::Drivable);
    EXPECT_TRUE(session.models().robot().distances().has_value());
    session.close();
    EXPECT_EQ(health.health(), Health::NoLink);
}

TEST(SessionsOverPty, EveryOpeningStartsANewEmptySessionAndKeepsTheMapAsChosen)
{
    PtyPair robot;
    Session session;
    session.openSerial(robot.slavePath(), 115200);
    ASSERT_TRUE(waitUntil([&] { return linkIs(session, LinkState::Open); }));
    robot.write(squareFrame(16, 16) + relayFrame(kMm) + odometryFrame(40, 0));
    ASSERT_TRUE(waitUntil([&] { return session.models().robot().totalDistanceMm() == 40; }));
    ASSERT_GT(session.models().log().rowCount(), 0);
    ASSERT_FALSE(session.models().history().isEmpty());

    session.close();
    session.openSerial(robot.slavePath(), 115200);
    ASSERT_TRUE(waitUntil([&] { return linkIs(session, LinkState::Open); }));
    // Only the new session's first words: asking the robot for its settings and phase.
    const int opening = openingRequestRows();
    ASSERT_TRUE(waitUntil([&] { return session.models().log().rowCount() == opening; }));
    EXPECT_EQ(session.models().log().entry(0).direction, ronny::recording::Direction::Sent);
    EXPECT_TRUE(session.models().history().isEmpty());
    EXPECT_FALSE(session.models().robot().distances().has_value());
    EXPECT_EQ(session.models().robot().totalDistanceMm(), 0);
    EXPECT_EQ(session.models().stats().totals().messages, 0);
    EXPECT_EQ(session.models().map().cell(QPoint(16, 16)), CellState::Drivable); // kept: the default
    // The new session's clock starts at zero.
    robot.write(relayFrame(kMm));
    ASSERT_TRUE(waitUntil([&] { return session.models().log().rowCount() == opening + 1; }));
    EXPECT_LT(session.models().log().entry(opening).timeUs, 2'000'000u);

    session.setKeepMapOnNewLink(false);
    session.close();
    session.openSerial(robot.slavePath(), 115200);
    ASSERT_TRUE(waitUntil([&] { return linkIs(session, LinkState::Open); }));
    EXPECT_EQ(session.models().map().cell(QPoint(16, 16)), CellState::Unexplored);
}
