// libFuzzer target for ronny-station's command line (app/station/
// command_line.cpp): the input, split at NUL bytes, is the argument list
// after the program's name. Whatever it holds, the parser either gives
// options the station can run with (a positive baud, a finite time of at
// least 0 before a screenshot, positive recording limits, a known dialect)
// or an answer to print and an exit status: 0 with text on stdout (--help,
// --version), 2 with "ronny-station: " and the reason on stderr.
#include <QString>
#include <QStringList>

#include <cmath>
#include <cstdint>
#include <cstdlib>

#include "station/command_line.hpp"

namespace {

void check(bool condition)
{
    if (!condition)
        std::abort();
}

void checkOptions(const ronny::station::StationOptions &options)
{
    check(options.baud > 0);
    check(std::isfinite(options.afterSeconds) && options.afterSeconds >= 0.0);
    check(options.recordingLimits.sessionBytes > 0 && options.recordingLimits.folderBytes > 0);
    check(options.dialect == RONNY_DIALECT_STANDARD || options.dialect == RONNY_DIALECT_2015);
    check(options.port.isEmpty() || options.replay.isEmpty()); // one source of data at a time
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t *data, std::size_t size)
{
    QStringList arguments{QStringLiteral("ronny-station")};
    QByteArray argument;
    for (std::size_t i = 0; i < size; ++i) {
        if (data[i] == 0) {
            arguments << QString::fromUtf8(argument);
            argument.clear();
        } else {
            argument.append(static_cast<char>(data[i]));
        }
    }
    if (size > 0)
        arguments << QString::fromUtf8(argument);
    const ronny::station::CommandLineResult result = ronny::station::parseCommandLine(arguments);
    if (result.run) {
        check(result.exitCode == 0 && result.output.isEmpty() && result.error.isEmpty());
        checkOptions(result.options);
    } else if (result.exitCode == 0) {
        check(!result.output.isEmpty() && result.error.isEmpty());
    } else {
        check(result.exitCode == 2 && result.output.isEmpty());
        check(result.error.startsWith(QStringLiteral("ronny-station: ")) && result.error.endsWith(QLatin1Char('\n')));
    }
    return 0;
}
