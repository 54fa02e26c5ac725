#include "link/link_state.hpp"

namespace ronny::link {

const char *linkStateName(LinkState state)
{
    switch (state) {
    case LinkState::Closed: return "closed";
    case LinkState::Opening: return "opening";
    case LinkState::Open: return "open";
    case LinkState::Lost: return "lost";
    case LinkState::Failed: return "failed";
    }
    return "?";
}

} // namespace ronny::link
