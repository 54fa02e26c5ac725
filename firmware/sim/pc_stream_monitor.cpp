#include "sim/pc_stream_monitor.hpp"

namespace ronny::sim {

PcStreamMonitor::PcStreamMonitor() { ronny_decoder_init(&decoder_, RONNY_DIALECT_STANDARD); }

void PcStreamMonitor::feed(const uint8_t *bytes, size_t length, SimTime now)
{
    now_ = now;
    ronny_decoder_feed(&decoder_, bytes, length, &PcStreamMonitor::onEvent, this);
}

uint32_t PcStreamMonitor::errors() const
{
    uint32_t total = 0;
    for (uint32_t count : decoder_.counters.errors)
        total += count;
    return total;
}

void PcStreamMonitor::onEvent(void *context, const ronny_event *event)
{
    static_cast<PcStreamMonitor *>(context)->handle(*event);
}

void PcStreamMonitor::handle(const ronny_event &event)
{
    if (event.kind != RONNY_EVENT_MESSAGE)
        return;
    const ronny_message &message = event.message;
    if (message.id < RONNY_MSG_COUNT)
        ++counts_[message.id];
    const MapCoordinate at{message.u.coordinates.x, message.u.coordinates.y};
    switch (message.id) {
    case RONNY_MSG_MAPPED_SQUARE: mappedSquares_.insert(at); break;
    case RONNY_MSG_MAPPED_WALL: mappedWalls_.insert(at); break;
    case RONNY_MSG_MAPPED_GOAL: goal_ = at; break;
    case RONNY_MSG_ODOMETRY:
        odometry_.push_back({now_, message.u.odometry.distance_mm, message.u.odometry.rotation_deg});
        break;
    default: break;
    }
}

} // namespace ronny::sim
