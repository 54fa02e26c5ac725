// Messages and events as JSON objects: the lines of `ronny decode` and
// `ronny encode` (docs/protocol.md).
#ifndef RONNY_MESSAGE_JSON_HPP
#define RONNY_MESSAGE_JSON_HPP

#include <nlohmann/json.hpp>

#include "protocol/ronny_message.hpp"

namespace ronny {

// JSON lines of `ronny decode`: {"offset", "header", "type", "from", "to", fields...}
// or {"type": "error", "kind", "offset", "byte"}.
nlohmann::ordered_json toJson(const Event &event);
// Only "type" and the fields (no offset/header/from/to).
nlohmann::ordered_json fieldsToJson(const Message &message);

// Inverse of toJson for messages: reads "type" and the fields; "offset",
// "header", "from" and "to" are ignored. Throws std::invalid_argument with a
// message naming the problem.
Message fromJson(const nlohmann::json &object, ronny_dialect dialect = RONNY_DIALECT_STANDARD);

} // namespace ronny

#endif // RONNY_MESSAGE_JSON_HPP
