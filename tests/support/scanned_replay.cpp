#include "tests/support/scanned_replay.hpp"

#include "link/replay_link.hpp"
#include "tests/support/event_loop.hpp"

namespace ronny::test {

bool openScannedReplay(session::Session &session, const QString &path, int timeoutMs)
{
    if (!session.openReplay(path)) {
        return false;
    }
    return waitUntil([&session] { return session.replay() && session.replay()->isScanned(); }, timeoutMs);
}

} // namespace ronny::test
