#include "cli/json_line.hpp"

#include <stdexcept>

#include "protocol/ronny_message_json.hpp"

namespace ronny::cli {

std::vector<uint8_t> encodeJsonLine(const std::string &line, ronny_dialect dialect)
{
    nlohmann::json object;
    try {
        object = nlohmann::json::parse(line);
    } catch (const nlohmann::json::exception &e) {
        // Syntax errors, and numbers beyond a double (1e999) alike.
        throw std::invalid_argument(std::string("not valid JSON (") + e.what() + ")");
    }
    const auto type = object.is_object() ? object.find("type") : object.end();
    if (type != object.end() && type->is_string() && type->get<std::string>() == "error") {
        auto byte = object.find("byte");
        if (byte == object.end() || !byte->is_string())
            throw std::invalid_argument("error line without \"byte\"");
        std::size_t used = 0;
        long value = -1;
        try {
            value = std::stol(byte->get<std::string>(), &used, 16);
        } catch (const std::exception &) {
        }
        if (value < 0 || value > 255 || used != byte->get<std::string>().size())
            throw std::invalid_argument("\"byte\" is not a byte like \"0x7f\"");
        return {static_cast<uint8_t>(value)};
    }
    return encode(fromJson(object, dialect));
}


} // namespace ronny::cli
