// Delays between reconnection attempts after a link is lost: 250 ms, doubling
// up to 4 s, so a Bluetooth link that drops for a moment comes back at once
// and one that stays away costs nearly nothing.
#ifndef RONNY_LINK_RECONNECT_BACKOFF_HPP
#define RONNY_LINK_RECONNECT_BACKOFF_HPP

namespace ronny::link {

class ReconnectBackoff {
public:
    static constexpr int kFirstDelayMs = 250;
    static constexpr int kLongestDelayMs = 4000;

    // The delay before the next attempt; each call doubles the following one.
    int nextDelayMs();
    int attempts() const { return attempts_; }
    void reset() { attempts_ = 0; }

private:
    int attempts_ = 0;
};

} // namespace ronny::link

#endif
