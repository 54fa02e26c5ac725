#include "station/open_failure_echo.hpp"

#include <cstdio>

namespace ronny::station {

namespace {
void echoOnStderr(const QString &reason)
{
    for (const QString &line : reason.trimmed().split(QLatin1Char('\n'))) {
        std::fputs(QStringLiteral("ronny-station: %1\n").arg(line).toLocal8Bit().constData(), stderr);
    }
    std::fflush(stderr);
}
} // namespace

void echoOpenFailuresOnStderr(session::Session &session)
{
    QObject::connect(&session, &session::Session::openFailed, &session, &echoOnStderr);
    QObject::connect(&session, &session::Session::stateChanged, &session,
                     [](link::LinkState state, const QString &text) {
                         if (state == link::LinkState::Failed) {
                             echoOnStderr(text);
                         }
                     });
}

} // namespace ronny::station
