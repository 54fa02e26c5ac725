#include "link/reconnect_backoff.hpp"

#include <algorithm>

namespace ronny::link {

int ReconnectBackoff::nextDelayMs()
{
    int delay = kFirstDelayMs;
    for (int i = 0; i < attempts_ && delay < kLongestDelayMs; ++i) {
        delay *= 2;
    }
    ++attempts_;
    return std::min(delay, kLongestDelayMs);
}

} // namespace ronny::link
