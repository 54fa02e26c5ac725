#include "recording/record.hpp"

namespace ronny::recording {

const char *directionName(Direction direction)
{
    return direction == Direction::Received ? "rx" : "tx";
}

std::string describe(const Damage &damage)
{
    std::string text = "damaged at byte " + std::to_string(damage.offset) + " (" +
                       std::to_string(damage.length) +
                       (damage.length == 1 ? " byte skipped): " : " bytes skipped): ");
    return text + damage.reason;
}

} // namespace ronny::recording
