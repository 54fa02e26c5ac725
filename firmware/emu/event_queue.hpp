// A time-ordered queue of actions. Actions due at the same moment run in the
// order they were scheduled, so a run is the same every time. An action may
// schedule more actions, also for the moment being processed.
#ifndef RONNY_EMU_EVENT_QUEUE_HPP
#define RONNY_EMU_EVENT_QUEUE_HPP

#include <cstdint>
#include <functional>
#include <limits>
#include <queue>
#include <vector>

namespace ronny::emu {

template <typename Time> class EventQueue {
public:
    static constexpr Time kNever = std::numeric_limits<Time>::max();

    void schedule(Time at, std::function<void()> action)
    {
        heap_.push(Entry{at, sequence_++, std::move(action)});
    }

    Time next() const { return heap_.empty() ? kNever : heap_.top().at; }
    // While an action runs: the time it was scheduled for (it may run a
    // little later, at the next point its owner looks).
    Time current() const { return current_; }
    bool empty() const { return heap_.empty(); }

    // Runs every action due at or before `upTo`, including ones scheduled
    // meanwhile; returns how many ran.
    int runDue(Time upTo)
    {
        int ran = 0;
        while (!heap_.empty() && heap_.top().at <= upTo) {
            // Moved out before the pop: the action may schedule others.
            std::function<void()> action = std::move(const_cast<Entry &>(heap_.top()).action);
            current_ = heap_.top().at;
            heap_.pop();
            action();
            ++ran;
        }
        return ran;
    }

    void clear() { heap_ = {}; }

private:
    struct Entry {
        Time at;
        uint64_t sequence;
        std::function<void()> action;
        bool operator>(const Entry &other) const
        {
            return at != other.at ? at > other.at : sequence > other.sequence;
        }
    };
    std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> heap_;
    uint64_t sequence_ = 0;
    Time current_ = 0;
};

} // namespace ronny::emu

#endif
