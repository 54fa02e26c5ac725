// `ronny export FILE --csv`: a recording's sensor readings as CSV, one row per
// sensor message the robot sent (0xB0, and 0x40 when the robot relays that):
// time, the five IR distances, and the distance driven so far (the sum of the
// odometry messages' distance_mm up to that row).
#include <cstdio>
#include <optional>
#include <string>
#include <vector>

#include "cli/output.hpp"
#include "cli/recording_input.hpp"
#include "cli/stream_args.hpp"
#include "cli/subcommand.hpp"
#include "protocol/ronny_message.hpp"
#include "recording/timed_decoder.hpp"

namespace ronny::cli {
namespace {

struct ExportArgs {
    std::string file;
    ronny_dialect dialect = RONNY_DIALECT_STANDARD;
};

std::optional<ExportArgs> exportUsage(const std::string &why)
{
    std::fprintf(stderr, "ronny export: %s\nusage: ronny export FILE|- --csv [--dialect standard|2015]\n",
                 why.c_str());
    return std::nullopt;
}

std::optional<ExportArgs> parseExportArgs(const std::vector<std::string> &args)
{
    ExportArgs parsed;
    bool csv = false;
    for (std::size_t i = 0; i < args.size(); ++i) {
        const std::string &arg = args[i];
        if (arg == "--csv") {
            csv = true;
        } else if (arg == "--dialect") {
            if (i + 1 >= args.size())
                return exportUsage("--dialect needs a value");
            auto dialect = parseDialect(args[++i]);
            if (!dialect)
                return exportUsage("unknown dialect \"" + args[i] + "\"");
            parsed.dialect = *dialect;
        } else if (arg.size() > 1 && arg[0] == '-') {
            return exportUsage("unknown option " + arg);
        } else if (!parsed.file.empty()) {
            return exportUsage("only one FILE may be given");
        } else {
            parsed.file = arg;
        }
    }
    if (parsed.file.empty())
        return exportUsage("FILE is missing");
    if (!csv)
        return exportUsage("choose the output format (--csv)");
    return parsed;
}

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

std::string csvHeader()
{
    std::string line = "t_s";
    for (unsigned sensor = 0; sensor < RONNY_IR_COUNT; ++sensor)
        line += std::string(",") + ronny_ir_sensor_name(sensor) + "_mm";
    return line + ",driven_mm\n";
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
    char time[32];
    std::snprintf(time, sizeof time, "%llu.%06llu",
                  static_cast<unsigned long long>(timeUs / 1000000),
                  static_cast<unsigned long long>(timeUs % 1000000));
    std::string line = time;
    for (uint16_t mm : distances.mm)
        line += "," + distanceCell(mm);
    return line + "," + std::to_string(drivenMm) + "\n";
}

} // namespace

int runExport(const std::vector<std::string> &args)
{
    auto parsed = parseExportArgs(args);
    if (!parsed)
        return 2;
    auto opened = openRecording("export", parsed->file);
    if (!opened)
        return 1;
    recording::TimedDecoder decoder(parsed->dialect);
    std::vector<recording::TimedEvent> events;
    long long drivenMm = 0;
    std::size_t rows = 0;
    // Rows are written as the records are read.
    const auto writeRows = [&] {
        std::string text;
        for (const recording::TimedEvent &timed : events) {
            if (timed.direction != recording::Direction::Received || timed.event.isError)
                continue;
            if (auto distance = drivenBy(timed.event.message))
                drivenMm += *distance;
            if (const Distances *distances = distancesOf(timed.event.message)) {
                text += csvRow(timed.timeUs, *distances, drivenMm);
                ++rows;
            }
        }
        events.clear();
        writeOut(text);
    };
    writeOut(csvHeader());
    recording::Record record;
    while (opened->stream->next(record)) {
        decoder.feed(record, events);
        writeRows();
    }
    decoder.finish(events);
    writeRows();
    if (!finishOutput("export"))
        return 1;
    std::fprintf(stderr, "ronny export: %zu rows\n", rows);
    return reportDamage("export", opened->input->name(), *opened->stream) ? 0 : 1;
}

} // namespace ronny::cli
