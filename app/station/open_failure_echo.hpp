// Every open that fails (a port, a maze, a recording; from the command line
// or the window) is said on stderr too, for the terminal the station was
// started from and for scripts (the window says it in its banner).
#ifndef RONNY_STATION_OPEN_FAILURE_ECHO_HPP
#define RONNY_STATION_OPEN_FAILURE_ECHO_HPP

#include "session/session.hpp"

namespace ronny::station {

// From now on, writes "ronny-station: <reason>" to stderr for each failed
// open of `session`, each line of a longer reason so prefixed.
void echoOpenFailuresOnStderr(session::Session &session);

} // namespace ronny::station

#endif
