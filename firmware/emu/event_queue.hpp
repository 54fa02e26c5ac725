// A time-ordered queue of actions. Actions due at the same moment run in the
// order they were scheduled, so a run is the same every time. An action may
// schedule more actions, also for the moment being processed.
//
// The chips' queues take an event for every timer edge and serial bit
// (about 160,000 a second per chip): the heap holds small plain entries,
// and the actions stay in slots of their own, so reordering the heap never
// moves a std::function.
#ifndef RONNY_EMU_EVENT_QUEUE_HPP
#define RONNY_EMU_EVENT_QUEUE_HPP

#include <algorithm>
#include <cstdint>
#include <functional>
#include <limits>
#include <vector>

namespace ronny::emu {

template <typename Time> class EventQueue {
public:
    static constexpr Time kNever = std::numeric_limits<Time>::max();

    void schedule(Time at, std::function<void()> action)
    {
        uint32_t slot;
        if (free_.empty()) {
            slot = static_cast<uint32_t>(actions_.size());
            actions_.push_back(std::move(action));
        } else {
            slot = free_.back();
            free_.pop_back();
            actions_[slot] = std::move(action);
        }
        heap_.push_back(Entry{at, sequence_++, slot});
        std::push_heap(heap_.begin(), heap_.end(), later);
    }

    Time next() const { return heap_.empty() ? kNever : heap_.front().at; }
    // While an action runs: the time it was scheduled for (it may run a
    // little later, at the next point its owner looks).
    Time current() const { return current_; }
    bool empty() const { return heap_.empty(); }

    // Runs every action due at or before `upTo`, including ones scheduled
    // meanwhile; returns how many ran.
    int runDue(Time upTo)
    {
        int ran = 0;
        while (!heap_.empty() && heap_.front().at <= upTo) {
            const Entry entry = heap_.front();
            std::pop_heap(heap_.begin(), heap_.end(), later);
            heap_.pop_back();
            // Moved out and its slot freed before it runs: it may schedule others.
            std::function<void()> action = std::move(actions_[entry.slot]);
            actions_[entry.slot] = nullptr;
            free_.push_back(entry.slot);
            current_ = entry.at;
            action();
            ++ran;
        }
        return ran;
    }

    void clear()
    {
        heap_.clear();
        actions_.clear();
        free_.clear();
    }

private:
    struct Entry {
        Time at;
        uint64_t sequence;
        uint32_t slot;
    };
    // The heap's order: the earliest first, then the first scheduled.
    static bool later(const Entry &a, const Entry &b)
    {
        return a.at != b.at ? a.at > b.at : a.sequence > b.sequence;
    }

    std::vector<Entry> heap_;
    std::vector<std::function<void()>> actions_;
    std::vector<uint32_t> free_;
    uint64_t sequence_ = 0;
    Time current_ = 0;
};

} // namespace ronny::emu

#endif
