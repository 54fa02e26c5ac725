// The states a link goes through, as the status bar and status line show them.
#ifndef RONNY_LINK_LINK_STATE_HPP
#define RONNY_LINK_LINK_STATE_HPP

#include <QMetaType>

namespace ronny::link {

enum class LinkState {
    Closed,  // not open (never opened, or closed by the user)
    Opening, // trying to open
    Open,    // bytes flow
    Lost,    // was open, the port vanished or failed; reconnecting with back-off
    Failed   // could not be opened; waits for the user
};

// "closed", "opening", "open", "lost", "failed"
const char *linkStateName(LinkState state);

} // namespace ronny::link

Q_DECLARE_METATYPE(ronny::link::LinkState)

#endif
