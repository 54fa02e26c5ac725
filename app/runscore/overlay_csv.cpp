#include "runscore/overlay_csv.hpp"

#include <cinttypes>
#include <cstdio>

namespace ronny::runscore {

namespace {
std::string csvText(const std::string &text)
{
    if (text.find_first_of(",\"\n\r") == std::string::npos) {
        return text;
    }
    std::string quoted = "\"";
    for (const char c : text) {
        quoted += c == '"' ? std::string("\"\"") : std::string(1, c);
    }
    return quoted + "\"";
}

std::string distanceCell(uint16_t mm)
{
    return mm == RONNY_IR_BELOW_RANGE || mm == RONNY_IR_ABOVE_RANGE ? std::string() : std::to_string(mm);
}

// Seconds with microseconds, signed: readings before the start are negative.
std::string secondsSince(uint64_t timeUs, uint64_t originUs)
{
    const bool before = timeUs < originUs;
    const uint64_t us = before ? originUs - timeUs : timeUs - originUs;
    char text[40];
    std::snprintf(text, sizeof text, "%s%" PRIu64 ".%06" PRIu64, before ? "-" : "", us / 1000000, us % 1000000);
    return text;
}

std::string gainCells(const RunTrace &trace)
{
    if (!trace.gains) {
        return ",,";
    }
    return std::to_string(trace.gains->kp) + "," + std::to_string(trace.gains->kd) + "," +
           std::to_string(trace.gains->trim);
}
} // namespace

bool writeOverlayCsv(std::ostream &out, const std::vector<NamedTrace> &runs)
{
    out << "run,file,kp,kd,trim,t_s,error_mm,regulated,on_straight";
    for (unsigned sensor = 0; sensor < RONNY_IR_COUNT; ++sensor) {
        out << ',' << ronny_ir_sensor_name(sensor) << "_mm";
    }
    out << '\n';
    for (std::size_t run = 0; run < runs.size(); ++run) {
        const RunTrace &trace = *runs[run].trace;
        const std::string prefix =
            std::to_string(run + 1) + "," + csvText(runs[run].name) + "," + gainCells(trace) + ",";
        for (const TracePoint &point : trace.points) {
            out << prefix << secondsSince(point.timeUs, trace.alignUs()) << ',';
            if (point.error.regulated()) {
                out << point.error.errorMm;
            }
            out << ',' << (point.error.regulated() ? 1 : 0) << ',' << (point.onStraight ? 1 : 0);
            for (const uint16_t mm : point.mm) {
                out << ',' << distanceCell(mm);
            }
            out << '\n';
        }
    }
    out.flush();
    return static_cast<bool>(out);
}

} // namespace ronny::runscore
