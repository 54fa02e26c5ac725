// ronny-station: the ground station of the Ronny rescue robot.
//
// With no arguments it opens the simulated robot in the bundled maze and
// starts an autonomous mission, so a new user sees everything work at once.
// On a machine with no display it runs on Qt's offscreen platform and saves a
// screenshot instead of showing a window.
#include <QApplication>
#include <QDir>
#include <QStandardPaths>
#include <QTimer>
#include <cstdio>
#include <memory>
#include <string>
#include <variant>
#include <vector>

#include "station/appearance.hpp"
#include "sim/robot_profile_argument.hpp"
#include "station/bundled_maze.hpp"
#include "station/command_line.hpp"
#include "station/main_window.hpp"
#include "station/open_failure_echo.hpp"
#include "station/station_settings.hpp"
#include "version/ronny_version.h"

namespace {

using ronny::station::StationOptions;

// No window can be seen: Qt was told to draw offscreen, or no platform was
// chosen and there is no X11 or Wayland display.
bool isHeadless()
{
    const QByteArray platform = qgetenv("QT_QPA_PLATFORM");
    if (!platform.isEmpty()) {
        return platform == "offscreen" || platform == "minimal";
    }
    return !qEnvironmentVariableIsSet("DISPLAY") && !qEnvironmentVariableIsSet("WAYLAND_DISPLAY");
}

void print(FILE *stream, const QString &text)
{
    std::fputs(text.toLocal8Bit().constData(), stream);
    std::fflush(stream);
}

// Saves the window as a PNG after `seconds` and quits with the outcome.
void scheduleScreenshot(ronny::station::MainWindow &window, const QString &file, double seconds)
{
    QTimer::singleShot(static_cast<int>(seconds * 1000), &window, [&window, file] {
        const bool saved = window.grab().save(file, "PNG");
        if (saved) {
            print(stdout, QStringLiteral("Screenshot saved to %1\n").arg(QDir::toNativeSeparators(file)));
        } else {
            print(stderr, QStringLiteral("ronny-station: could not write the screenshot %1\n").arg(file));
        }
        QCoreApplication::exit(saved ? 0 : 1);
    });
}

// Sessions go to the user's data folder (…/ronny/ronny-station/sessions on
// Linux) unless the options say otherwise.
QString sessionDirectory(const StationOptions &options)
{
    if (!options.record) {
        return {};
    }
    if (!options.sessionDir.isEmpty()) {
        return options.sessionDir;
    }
    return QDir(QStandardPaths::writableLocation(QStandardPaths::AppDataLocation))
        .filePath(QStringLiteral("sessions"));
}

// The simulated robot's profile of --robot (the nominal robot without);
// false after saying on stderr what is wrong with the file.
bool loadRobotOption(const StationOptions &options, ronny::sim::RobotProfile *robot)
{
    if (options.robot.isEmpty()) {
        return true;
    }
    const QString folder = ronny::station::bundledRobotFolder(QCoreApplication::applicationDirPath());
    auto read = ronny::sim::readRobotProfileArgument(options.robot.toStdString(), folder.toStdString());
    if (const auto *problems = std::get_if<std::vector<std::string>>(&read)) {
        for (const std::string &problem : *problems) {
            print(stderr, QStringLiteral("ronny-station: %1\n").arg(QString::fromStdString(problem)));
        }
        return false;
    }
    *robot = std::get<ronny::sim::RobotProfile>(read);
    return true;
}

// Opens what the options ask for; false when an explicitly named maze or a
// replay cannot be used (the reason is on the window's status line and in
// its banner).
bool openTheRobot(ronny::station::MainWindow &window, const ronny::station::StationSettings &settings,
                  const StationOptions &options, const ronny::sim::RobotProfile &robot)
{
    ronny::session::Session &session = window.session();
    session.setSimulationRobot(robot);
    // --dialect, else the one last used on the port.
    const std::optional<ronny_dialect> remembered = settings.dialectOf(options.port);
    window.useDialect(options.dialectGiven || !remembered ? options.dialect : *remembered);
    session.setRecordingDirectory(sessionDirectory(options));
    session.setRecordingLimits(options.recordingLimits);
    if (!options.replay.isEmpty()) {
        return session.openReplay(options.replay); // paused at the start, as from the session list
    }
    const QString bundled = ronny::station::bundledMazePath();
    const QString maze = options.simMaze.isEmpty() ? bundled : options.simMaze;
    session.setSimulationMaze(maze);
    if (!options.port.isEmpty()) {
        session.openSerial(options.port, options.baud);
        return true;
    }
    if (maze.isEmpty()) {
        return true; // no bundled maze installed: start with nothing open
    }
    if (!session.openSimulation(maze)) {
        return options.simMaze.isEmpty();
    }
    window.startSimulatedMission();
    return true;
}

// A port opens on the link's thread, so its outcome comes after start-up. A
// run that nobody can see ends when the port cannot be opened, status 2
// (the reason is on stderr: echoOpenFailuresOnStderr).
void endTheRunOnAFailedPortOpen(ronny::session::Session &session)
{
    auto watch = std::make_shared<QMetaObject::Connection>();
    *watch = QObject::connect(&session, &ronny::session::Session::stateChanged, &session,
                              [watch](ronny::link::LinkState state, const QString &) {
                                  if (state == ronny::link::LinkState::Opening) {
                                      return;
                                  }
                                  QObject::disconnect(*watch); // the first outcome only
                                  if (state == ronny::link::LinkState::Failed) {
                                      QCoreApplication::exit(2);
                                  }
                              });
}

} // namespace

int main(int argc, char *argv[])
{
    const bool headless = isHeadless();
    if (headless && !qEnvironmentVariableIsSet("QT_QPA_PLATFORM")) {
        qputenv("QT_QPA_PLATFORM", "offscreen");
    }
    QApplication app(argc, argv);
    QApplication::setOrganizationName(QStringLiteral("ronny"));
    QApplication::setApplicationName(QStringLiteral("ronny-station"));
    QApplication::setApplicationVersion(QStringLiteral(RONNY_VERSION));

    const auto parsed = ronny::station::parseCommandLine(QApplication::arguments());
    if (!parsed.run) {
        print(stdout, parsed.output);
        print(stderr, parsed.error);
        return parsed.exitCode;
    }
    StationOptions options = parsed.options;
    ronny::station::applyAppearance(options.appearance);
    ronny::sim::RobotProfile robot;
    if (!loadRobotOption(options, &robot)) {
        return 2;
    }
    const bool autoScreenshot = headless && options.screenshot.isEmpty();
    if (autoScreenshot) {
        options.screenshot = QStringLiteral("ronny-station-screenshot.png");
        options.afterSeconds = 10;
        print(stdout, QStringLiteral("No display: running offscreen; a screenshot will be saved as %1 "
                                     "after %2 s.\n")
                          .arg(options.screenshot)
                          .arg(options.afterSeconds));
    }

    ronny::station::StationSettings settings;
    ronny::station::MainWindow window(settings);
    if (headless) {
        window.resize(1280, 720); // the offscreen screen is smaller than a laptop's
    }
    ronny::station::echoOpenFailuresOnStderr(window.session());
    if (!options.port.isEmpty() && autoScreenshot) {
        endTheRunOnAFailedPortOpen(window.session());
    }
    if (!openTheRobot(window, settings, options, robot)) {
        // Said on stderr and in the window, which stays open for another
        // choice; only a run that nobody can see ends here.
        if (autoScreenshot) {
            return 2;
        }
    }
    if (!options.screenshot.isEmpty()) {
        scheduleScreenshot(window, options.screenshot, options.afterSeconds);
    }
    if (headless) {
        window.show();
    } else {
        window.showForScreen();
    }
    return app.exec();
}
