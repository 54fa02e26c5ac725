#include "link/link_state.hpp"

#include <QtGlobal>

namespace ronny::link {

const char *linkStateName(LinkState state)
{
    switch (state) {
    case LinkState::Closed: return QT_TRANSLATE_NOOP("LinkState", "closed");
    case LinkState::Opening: return QT_TRANSLATE_NOOP("LinkState", "opening");
    case LinkState::Open: return QT_TRANSLATE_NOOP("LinkState", "open");
    case LinkState::Lost: return QT_TRANSLATE_NOOP("LinkState", "lost");
    case LinkState::Failed: return QT_TRANSLATE_NOOP("LinkState", "failed");
    }
    return "?";
}

} // namespace ronny::link
