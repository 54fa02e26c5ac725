#include "station/command_line.hpp"

#include <QCommandLineParser>
#include <QObject>
#include <utility>

#include "link/serial_link.hpp"
#include "version/ronny_version.h"

namespace ronny::station {

namespace {
CommandLineResult failure(const QString &message)
{
    CommandLineResult result;
    result.run = false;
    result.exitCode = 2;
    result.error = QStringLiteral("ronny-station: %1\nTry 'ronny-station --help'.\n").arg(message);
    return result;
}

// An option whose value is a size in megabytes, defaulting to
// `defaultBytes` (the recorder's own default, so it is written once);
// `description` says "%1" where the default goes.
QCommandLineOption megabytesOption(const QString &name, const QString &description, qint64 defaultBytes)
{
    const QString megabytes = QString::number(defaultBytes >> 20);
    return QCommandLineOption(name, description.arg(megabytes), QStringLiteral("MB"), megabytes);
}
} // namespace

CommandLineResult parseCommandLine(const QStringList &arguments)
{
    QCommandLineParser parser;
    parser.setApplicationDescription(QObject::tr(
        "Ground station of the Ronny rescue robot: live map, sensors, manual driving and "
        "regulator tuning over the robot's serial (Bluetooth) link.\n"
        "With no arguments it opens the simulated robot in a bundled maze."));
    const QCommandLineOption port(QStringLiteral("port"), QObject::tr("Open the robot's serial port PATH."),
                                  QStringLiteral("PATH"));
    const QCommandLineOption baud(QStringLiteral("baud"), QObject::tr("Baud rate (default 115200)."),
                                  QStringLiteral("N"), QString::number(link::SerialLink::kDefaultBaud));
    const QCommandLineOption sim(QStringLiteral("sim"),
                                 QObject::tr("Drive the in-process simulated robot in maze file MAZE."),
                                 QStringLiteral("MAZE"));
    const QCommandLineOption robot(QStringLiteral("robot"),
                                   QObject::tr("The simulated robot's profile: a file or a bundled name "
                                               "(nominal, 2015-measured; default nominal)."),
                                   QStringLiteral("PROFILE"));
    const QCommandLineOption screenshot(QStringLiteral("screenshot"),
                                        QObject::tr("Save the main window as a PNG FILE and exit."),
                                        QStringLiteral("FILE"));
    const QCommandLineOption after(QStringLiteral("after"),
                                   QObject::tr("Seconds to run before --screenshot (default 3)."),
                                   QStringLiteral("SECONDS"), QStringLiteral("3"));
    const QCommandLineOption dialect(QStringLiteral("dialect"),
                                     QObject::tr("Protocol dialect: standard (default) or 2015 "
                                                 "(the original robot's firmware)."),
                                     QStringLiteral("NAME"), QStringLiteral("standard"));
    const QCommandLineOption noRecord(QStringLiteral("no-record"),
                                      QObject::tr("Do not record the session (recording is on by default)."));
    const QCommandLineOption sessionDir(QStringLiteral("session-dir"),
                                        QObject::tr("Record sessions into DIR instead of the user's data folder."),
                                        QStringLiteral("DIR"));
    const link::RecordingLimits defaults;
    const QCommandLineOption maxSession = megabytesOption(
        QStringLiteral("max-session-mb"), QObject::tr("Continue a session in a new file after MB megabytes (default %1)."),
        defaults.sessionBytes);
    const QCommandLineOption maxFolder = megabytesOption(
        QStringLiteral("max-folder-mb"),
        QObject::tr("Keep at most MB megabytes of sessions; the oldest go first (default %1)."), defaults.folderBytes);
    const QCommandLineOption replay(QStringLiteral("replay"),
                                    QObject::tr("Replay the session recording FILE (nothing is sent)."),
                                    QStringLiteral("FILE"));
    const QCommandLineOption fontScale(QStringLiteral("font-scale"),
                                       QObject::tr("Draw the window's texts at F times the desktop's font size "
                                                   "(%1 to %2, default 1).")
                                           .arg(kSmallestFontScale)
                                           .arg(kLargestFontScale),
                                       QStringLiteral("F"), QStringLiteral("1"));
    const QCommandLineOption palette(QStringLiteral("palette"),
                                     QObject::tr("Colours: desktop (the desktop theme's, default), light or dark."),
                                     QStringLiteral("NAME"), QStringLiteral("desktop"));
    const QCommandLineOption help = parser.addHelpOption();
    const QCommandLineOption version = parser.addVersionOption();
    parser.addOptions({port, baud, sim, robot, screenshot, after, dialect, noRecord, sessionDir, maxSession, maxFolder,
                       replay, fontScale, palette});

    if (!parser.parse(arguments)) {
        return failure(parser.errorText());
    }
    CommandLineResult result;
    if (parser.isSet(help)) {
        result.run = false;
        result.output = parser.helpText();
        return result;
    }
    if (parser.isSet(version)) {
        result.run = false;
        result.output = QStringLiteral("ronny-station %1\n").arg(QStringLiteral(RONNY_VERSION));
        return result;
    }
    if (!parser.positionalArguments().isEmpty()) {
        return failure(QObject::tr("unexpected argument '%1'").arg(parser.positionalArguments().first()));
    }
    StationOptions &options = result.options;
    options.port = parser.value(port);
    options.simMaze = parser.value(sim);
    if (!options.port.isEmpty() && !options.simMaze.isEmpty()) {
        return failure(QObject::tr("--port and --sim exclude each other"));
    }
    options.robot = parser.value(robot);
    if (!options.robot.isEmpty() && !options.port.isEmpty()) {
        return failure(QObject::tr("--robot is the simulated robot's, not a port's"));
    }
    bool ok = false;
    options.baud = parser.value(baud).toInt(&ok);
    if (!ok || options.baud <= 0) {
        return failure(QObject::tr("--baud needs a positive whole number, not '%1'").arg(parser.value(baud)));
    }
    options.screenshot = parser.value(screenshot);
    options.afterSeconds = parser.value(after).toDouble(&ok);
    // Written so that NaN ("nan" reads as a number) is refused too.
    if (!ok || !(options.afterSeconds >= 0 && options.afterSeconds <= 24 * 3600)) {
        return failure(QObject::tr("--after needs a number of seconds, not '%1'").arg(parser.value(after)));
    }
    if (parser.isSet(after) && options.screenshot.isEmpty()) {
        return failure(QObject::tr("--after only goes with --screenshot"));
    }
    options.replay = parser.value(replay);
    if (!options.replay.isEmpty() && (!options.port.isEmpty() || !options.simMaze.isEmpty() || !options.robot.isEmpty())) {
        return failure(QObject::tr("--replay excludes --port, --sim and --robot"));
    }
    options.record = !parser.isSet(noRecord);
    options.sessionDir = parser.value(sessionDir);
    if (!options.record && !options.sessionDir.isEmpty()) {
        return failure(QObject::tr("--no-record and --session-dir exclude each other"));
    }
    for (const auto &[option, limit] : {std::pair{&maxSession, &options.recordingLimits.sessionBytes},
                                        std::pair{&maxFolder, &options.recordingLimits.folderBytes}}) {
        const qint64 megabytes = parser.value(*option).toLongLong(&ok);
        if (!ok || megabytes < 1 || megabytes > (qint64{1} << 30)) {
            return failure(QObject::tr("--%1 needs a whole number of megabytes, not '%2'")
                               .arg(option->names().first(), parser.value(*option)));
        }
        *limit = megabytes << 20;
    }
    options.appearance.fontScale = parser.value(fontScale).toDouble(&ok);
    if (!ok || !(options.appearance.fontScale >= kSmallestFontScale &&
                 options.appearance.fontScale <= kLargestFontScale)) {
        return failure(QObject::tr("--font-scale needs a number from %1 to %2, not '%3'")
                           .arg(kSmallestFontScale)
                           .arg(kLargestFontScale)
                           .arg(parser.value(fontScale)));
    }
    const std::optional<PaletteChoice> paletteChoice = paletteChoiceNamed(parser.value(palette));
    if (!paletteChoice) {
        return failure(QObject::tr("--palette is 'desktop', 'light' or 'dark', not '%1'").arg(parser.value(palette)));
    }
    options.appearance.palette = *paletteChoice;
    options.dialectGiven = parser.isSet(dialect);
    const QString dialectName = parser.value(dialect);
    if (dialectName == QLatin1String("standard")) {
        options.dialect = RONNY_DIALECT_STANDARD;
    } else if (dialectName == QLatin1String("2015")) {
        options.dialect = RONNY_DIALECT_2015;
    } else {
        return failure(QObject::tr("--dialect is 'standard' or '2015', not '%1'").arg(dialectName));
    }
    return result;
}

} // namespace ronny::station
