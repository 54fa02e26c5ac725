// The link's health from the times bytes and link states arrive.
#include <QSignalSpy>
#include <gtest/gtest.h>

#include "model/link_health.hpp"

using namespace ronny::model;

TEST(LinkHealth, LiveWhileBytesComeQuietAfterHalfASecondOfSilence)
{
    LinkHealth health;
    EXPECT_EQ(health.health(), Health::NoLink);
    health.linkOpened(1000);
    EXPECT_EQ(health.health(), Health::Live);
    EXPECT_FALSE(health.ageMs());
    health.bytesArrived(1100);
    health.tick(1300);
    EXPECT_EQ(health.health(), Health::Live);
    EXPECT_EQ(*health.ageMs(), 200);
    health.tick(1600);
    EXPECT_EQ(health.health(), Health::Live); // exactly 0.5 s is not yet silence
    health.tick(1601);
    EXPECT_EQ(health.health(), Health::Quiet);
    EXPECT_EQ(health.ageText(), QStringLiteral("0.5 s"));
    health.bytesArrived(1700);
    EXPECT_EQ(health.health(), Health::Live);
    EXPECT_TRUE(health.isCurrent());
}

TEST(LinkHealth, AnOpenLinkThatNeverSpeaksTurnsQuiet)
{
    LinkHealth health;
    health.linkOpened(0);
    health.tick(400);
    EXPECT_EQ(health.health(), Health::Live);
    health.tick(700);
    EXPECT_EQ(health.health(), Health::Quiet);
    EXPECT_FALSE(health.isCurrent());
    EXPECT_TRUE(health.ageText().isEmpty());
}

TEST(LinkHealth, LostUntilTheLinkReturnsAndABytesArrives)
{
    LinkHealth health;
    QSignalSpy changes(&health, &LinkHealth::healthChanged);
    health.linkOpened(0);
    health.bytesArrived(100);
    health.linkLost(300);
    EXPECT_EQ(health.health(), Health::Lost);
    EXPECT_EQ(health.outages(), 1);
    health.tick(15100);
    EXPECT_EQ(health.health(), Health::Lost); // silence does not make it merely quiet
    EXPECT_EQ(health.ageText(), QStringLiteral("15 s"));
    health.linkReturned(15200);
    EXPECT_EQ(health.health(), Health::Quiet); // nothing new on screen yet
    health.bytesArrived(15300);
    EXPECT_EQ(health.health(), Health::Live);
    health.tick(200000);
    EXPECT_EQ(health.ageText(), QStringLiteral("3 min"));
    health.linkClosed();
    EXPECT_EQ(health.health(), Health::NoLink);
    ASSERT_EQ(changes.size(), 6); // live, lost, quiet, live, quiet, no link
    EXPECT_EQ(changes[1][0].value<Health>(), Health::Lost);
}
