#include "recording/timed_event_json.hpp"

#include "protocol/ronny_message_json.hpp"

namespace ronny::recording {

nlohmann::ordered_json toJson(const TimedEvent &event)
{
    nlohmann::ordered_json line;
    line["t"] = static_cast<double>(event.timeUs) / 1e6;
    line["dir"] = directionName(event.direction);
    const nlohmann::ordered_json fields = ronny::toJson(event.event);
    for (auto &[key, value] : fields.items())
        line[key] = value;
    return line;
}

} // namespace ronny::recording
