// Tuning input: what a gain or a trim typed by the user becomes, or why it
// is refused.
#include <gtest/gtest.h>

#include "widgets/tuning_input.hpp"

using namespace ronny::widgets;

TEST(TuningInput, Gains)
{
    EXPECT_EQ(parseGain(QStringLiteral("3200")).wireValue, 100);
    EXPECT_EQ(parseGain(QStringLiteral(" 4640 ")).wireValue, 145);
    EXPECT_EQ(parseGain(QStringLiteral("0")).wireValue, 0);
    EXPECT_EQ(parseGain(QStringLiteral("8160")).wireValue, 255);
    EXPECT_EQ(parseGain(QStringLiteral("3200")).message, QStringLiteral("sends byte 100"));
    for (const char *bad : {"", "3201", "-32", "8192", "abc", "32.0", "1e3"}) {
        const TuningInput input = parseGain(QString::fromLatin1(bad));
        EXPECT_FALSE(input.accepted()) << bad;
        EXPECT_FALSE(input.message.isEmpty()) << bad;
    }
    EXPECT_TRUE(parseGain(QStringLiteral("3210")).message.contains(QStringLiteral("3200 or 3232")));
}

TEST(TuningInput, MotorTrim)
{
    EXPECT_EQ(parseMotorTrim(QStringLiteral("-128")).wireValue, -128);
    EXPECT_EQ(parseMotorTrim(QStringLiteral("127")).wireValue, 127);
    EXPECT_EQ(parseMotorTrim(QStringLiteral("-5")).wireValue, -5);
    for (const char *bad : {"", "128", "-129", "1.5", "five"}) {
        EXPECT_FALSE(parseMotorTrim(QString::fromLatin1(bad)).accepted()) << bad;
    }
}
