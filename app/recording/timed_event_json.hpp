// A timed event as a `ronny decode` JSON line of a recording.
#ifndef RONNY_RECORDING_TIMED_EVENT_JSON_HPP
#define RONNY_RECORDING_TIMED_EVENT_JSON_HPP

#include <nlohmann/json.hpp>

#include "recording/timed_event.hpp"

namespace ronny::recording {

// "t" (seconds) and "dir" ("rx" or "tx"), then the keys of ronny::toJson(event).
nlohmann::ordered_json toJson(const TimedEvent &event);

} // namespace ronny::recording

#endif
