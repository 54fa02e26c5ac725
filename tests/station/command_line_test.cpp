// The command line of ronny-station.
#include <gtest/gtest.h>

#include "station/command_line.hpp"
#include "version/ronny_version.h"

using namespace ronny::station;

namespace {
CommandLineResult parse(QStringList arguments)
{
    arguments.prepend(QStringLiteral("ronny-station"));
    return parseCommandLine(arguments);
}
} // namespace

TEST(CommandLine, NoArgumentsRunsWithDefaults)
{
    const auto result = parse({});
    EXPECT_TRUE(result.run);
    EXPECT_TRUE(result.options.port.isEmpty());
    EXPECT_TRUE(result.options.simMaze.isEmpty());
    EXPECT_EQ(result.options.baud, 115200);
    EXPECT_EQ(result.options.dialect, RONNY_DIALECT_STANDARD);
}

TEST(CommandLine, PortBaudScreenshot)
{
    const auto result = parse({"--port", "/dev/rfcomm0", "--baud", "57600", "--screenshot", "shot.png",
                               "--after", "2.5", "--dialect", "2015"});
    ASSERT_TRUE(result.run) << result.error.toStdString();
    EXPECT_EQ(result.options.port, QStringLiteral("/dev/rfcomm0"));
    EXPECT_EQ(result.options.baud, 57600);
    EXPECT_EQ(result.options.screenshot, QStringLiteral("shot.png"));
    EXPECT_DOUBLE_EQ(result.options.afterSeconds, 2.5);
    EXPECT_EQ(result.options.dialect, RONNY_DIALECT_2015);
}

TEST(CommandLine, VersionComesFromTheProject)
{
    const auto result = parse({"--version"});
    EXPECT_FALSE(result.run);
    EXPECT_EQ(result.exitCode, 0);
    EXPECT_EQ(result.output, QStringLiteral("ronny-station " RONNY_VERSION "\n"));
}

TEST(CommandLine, HelpListsTheOptions)
{
    const auto result = parse({"--help"});
    EXPECT_FALSE(result.run);
    EXPECT_EQ(result.exitCode, 0);
    for (const char *option : {"--port", "--baud", "--sim", "--screenshot", "--after", "--version"}) {
        EXPECT_TRUE(result.output.contains(QLatin1String(option))) << option;
    }
}

TEST(CommandLine, BadInputGivesAClearErrorAndStatusTwo)
{
    const QList<QStringList> bad = {
        {"--baud", "fast"}, {"--baud", "-5"}, {"--after", "2"}, {"--screenshot", "a.png", "--after", "soon"},
        {"--screenshot", "a.png", "--after", "nan"}, {"--screenshot", "a.png", "--after", "inf"},
        {"--port", "/dev/x", "--sim", "m.maze"}, {"--dialect", "1999"}, {"--frobnicate"}, {"stray"},
    };
    for (const QStringList &arguments : bad) {
        const auto result = parse(arguments);
        EXPECT_FALSE(result.run) << arguments.join(' ').toStdString();
        EXPECT_EQ(result.exitCode, 2);
        EXPECT_TRUE(result.error.startsWith(QStringLiteral("ronny-station: "))) << result.error.toStdString();
    }
}

TEST(ReplayCommandLine, ReplayOptionAndItsConflicts)
{
    const auto parsed = parseCommandLine({QStringLiteral("ronny-station"), QStringLiteral("--replay"), QStringLiteral("a.ronnyrec")});
    ASSERT_TRUE(parsed.run);
    EXPECT_EQ(parsed.options.replay, QStringLiteral("a.ronnyrec"));
    const auto both = parseCommandLine({QStringLiteral("ronny-station"), QStringLiteral("--replay"), QStringLiteral("a"),
                                        QStringLiteral("--port"), QStringLiteral("/dev/x")});
    EXPECT_FALSE(both.run);
    EXPECT_EQ(both.exitCode, 2);
    const auto noRecord = parseCommandLine({QStringLiteral("ronny-station"), QStringLiteral("--no-record")});
    ASSERT_TRUE(noRecord.run);
    EXPECT_FALSE(noRecord.options.record);
}

TEST(CommandLine, RobotProfileGoesWithTheSimulatedRobotOnly)
{
    const auto measured = parse({"--sim", "m.txt", "--robot", "2015-measured"});
    ASSERT_TRUE(measured.run) << measured.error.toStdString();
    EXPECT_EQ(measured.options.robot, QStringLiteral("2015-measured"));
    EXPECT_TRUE(parse({}).options.robot.isEmpty());
    EXPECT_TRUE(parse({"--help"}).output.contains(QStringLiteral("--robot")));
    for (const QStringList &arguments : QList<QStringList>{{"--port", "/dev/x", "--robot", "nominal"},
                                                           {"--replay", "a.ronnyrec", "--robot", "nominal"},
                                                           {"--robot"}}) {
        const auto refused = parse(arguments);
        EXPECT_FALSE(refused.run) << arguments.join(' ').toStdString();
        EXPECT_EQ(refused.exitCode, 2);
    }
}

TEST(CommandLine, RecordingLimitsInMegabytes)
{
    const auto defaults = parse({});
    EXPECT_EQ(defaults.options.recordingLimits.sessionBytes, 256ll << 20);
    EXPECT_EQ(defaults.options.recordingLimits.folderBytes, 4096ll << 20);
    const auto set = parse({"--max-session-mb", "64", "--max-folder-mb", "1024"});
    ASSERT_TRUE(set.error.isEmpty()) << set.error.toStdString();
    EXPECT_EQ(set.options.recordingLimits.sessionBytes, 64ll << 20);
    EXPECT_EQ(set.options.recordingLimits.folderBytes, 1024ll << 20);
    const auto bad = parse({"--max-folder-mb", "lots"});
    EXPECT_TRUE(bad.error.contains(QStringLiteral("--max-folder-mb needs a whole number of megabytes"))) << bad.error.toStdString();
}

TEST(CommandLine, FontScaleAndPalette)
{
    const auto defaults = parse({});
    EXPECT_DOUBLE_EQ(defaults.options.appearance.fontScale, 1.0);
    EXPECT_EQ(defaults.options.appearance.palette, PaletteChoice::Desktop);
    const auto chosen = parse({"--font-scale", "1.25", "--palette", "dark"});
    ASSERT_TRUE(chosen.run) << chosen.error.toStdString();
    EXPECT_DOUBLE_EQ(chosen.options.appearance.fontScale, 1.25);
    EXPECT_EQ(chosen.options.appearance.palette, PaletteChoice::Dark);
    for (const char *bad : {"0", "nan", "4", "big"}) {
        const auto refused = parse({"--font-scale", bad});
        EXPECT_FALSE(refused.run) << bad;
        EXPECT_TRUE(refused.error.contains(QStringLiteral("--font-scale needs a number from 0.5 to 3")))
            << refused.error.toStdString();
    }
    const auto unknown = parse({"--palette", "blue"});
    EXPECT_FALSE(unknown.run);
    EXPECT_TRUE(unknown.error.contains(QStringLiteral("'blue'"))) << unknown.error.toStdString();
}
