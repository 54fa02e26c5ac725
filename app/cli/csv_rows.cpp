#include "cli/csv_rows.hpp"

#include <cstdio>
#include <optional>

#include "protocol/ronny_message.hpp"

namespace ronny::cli {

std::string csvTime(uint64_t timeUs)
{
    char time[32];
    std::snprintf(time, sizeof time, "%llu.%06llu", static_cast<unsigned long long>(timeUs / 1000000),
                  static_cast<unsigned long long>(timeUs % 1000000));
    return time;
}

namespace {

// The five distances of a sensor message, or nothing for any other message.
const Distances *distancesOf(const Message &message)
{
    if (auto *relay = std::get_if<Msg<RONNY_MSG_SENSOR_RELAY>>(&message))
        return relay;
    if (auto *readings = std::get_if<Msg<RONNY_MSG_SENSOR_READINGS>>(&message))
        return readings;
    return nullptr;
}

// The distance of an odometry message (either dialect), or nothing.
std::optional<int> drivenBy(const Message &message)
{
    if (auto *odometry = std::get_if<Msg<RONNY_MSG_ODOMETRY>>(&message))
        return odometry->distance_mm;
    if (auto *odometry2015 = std::get_if<Msg<RONNY_MSG_ODOMETRY_2015>>(&message))
        return odometry2015->distance_mm;
    return std::nullopt;
}

// Out-of-range readings are empty cells: they are not distances.
std::string distanceCell(uint16_t mm)
{
    if (mm == RONNY_IR_BELOW_RANGE || mm == RONNY_IR_ABOVE_RANGE)
        return "";
    return std::to_string(mm);
}

std::string csvRow(uint64_t timeUs, const Distances &distances, long long drivenMm)
{
    std::string line = csvTime(timeUs);
    for (uint16_t mm : distances.mm)
        line += "," + distanceCell(mm);
    return line + "," + std::to_string(drivenMm) + "\n";
}

} // namespace

std::string CsvRows::header()
{
    std::string line = "t_s";
    for (unsigned sensor = 0; sensor < RONNY_IR_COUNT; ++sensor)
        line += std::string(",") + ronny_ir_sensor_name(sensor) + "_mm";
    return line + ",driven_mm\n";
}

void CsvRows::add(const recording::TimedEvent &timed, std::string &text)
{
    if (timed.direction != recording::Direction::Received || timed.event.isError)
        return;
    if (auto distance = drivenBy(timed.event.message))
        drivenMm_ += *distance;
    if (const Distances *distances = distancesOf(timed.event.message)) {
        text += csvRow(timed.timeUs, *distances, drivenMm_);
        ++rows_;
    }
}

} // namespace ronny::cli
