// The command line of ronny-station (QCommandLineParser), parsed into options
// or into an answer to print (--help, --version, an error).
#ifndef RONNY_STATION_COMMAND_LINE_HPP
#define RONNY_STATION_COMMAND_LINE_HPP

#include <QString>
#include <QStringList>

#include "link/session_recorder.hpp"
#include "station/appearance_choice.hpp"
#include "protocol/ronny_protocol.h"

namespace ronny::station {

struct StationOptions {
    QString port;              // --port PATH
    qint32 baud = 115200;      // --baud N
    QString simMaze;           // --sim MAZE
    QString robot;             // --robot PROFILE (a file or a bundled name)
    QString screenshot;        // --screenshot FILE
    double afterSeconds = 3.0; // --after SECONDS
    ronny_dialect dialect = RONNY_DIALECT_STANDARD; // --dialect standard|2015
    bool dialectGiven = false;                      // else the port's remembered one
    bool record = true;        // false with --no-record
    QString replay;            // --replay FILE
    QString sessionDir;        // --session-dir DIR (empty: the user's data folder)
    link::RecordingLimits recordingLimits; // --max-session-mb, --max-folder-mb
    Appearance appearance;     // --font-scale F, --palette desktop|light|dark
};

struct CommandLineResult {
    bool run = true;   // false: print `output` (or `error`) and exit
    int exitCode = 0;
    QString output;    // for stdout
    QString error;     // for stderr
    StationOptions options;
};

// `arguments` includes the program name, as QCoreApplication::arguments().
CommandLineResult parseCommandLine(const QStringList &arguments);

} // namespace ronny::station

#endif
