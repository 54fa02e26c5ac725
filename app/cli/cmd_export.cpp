// `ronny export FILE --csv`: a recording's sensor readings as CSV (the rows:
// cli/csv_rows.hpp). `ronny export FILE --track`: the station's estimate of
// the robot's pose through the recording as CSV (cli/track_rows.hpp).
#include <cstdio>
#include <optional>
#include <string>
#include <vector>

#include "cli/csv_rows.hpp"
#include "cli/help_argument.hpp"
#include "cli/output.hpp"
#include "cli/recording_input.hpp"
#include "cli/stream_args.hpp"
#include "cli/subcommand.hpp"
#include "cli/track_rows.hpp"
#include "recording/timed_decoder.hpp"

namespace ronny::cli {
namespace {

struct ExportArgs {
    std::string file;
    std::optional<ronny_dialect> dialect;
    bool track = false;
};

constexpr const char *kExportUsage =
    "usage: ronny export FILE|- --csv|--track [--dialect standard|2015]\n"
    "  --csv    the sensor readings: time_s, the five IR distances, driven_mm\n"
    "  --track  the station's estimate of the robot's pose: time_s, x_mm, y_mm, heading_deg, source\n"
    "           (the dialect is the recording's own unless --dialect says otherwise)\n";

std::optional<ExportArgs> exportUsage(const std::string &why)
{
    std::fprintf(stderr, "ronny export: %s\n%s", why.c_str(), kExportUsage);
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
        } else if (arg == "--track") {
            parsed.track = true;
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
    if (csv == parsed.track)
        return exportUsage(csv ? "choose one output format, --csv or --track" : "choose the output format (--csv or --track)");
    return parsed;
}

// Writes one row per event as the records are read (a recording of any
// length in constant memory): `Rows` is CsvRows or TrackRows.
template <typename Rows> bool exportRows(OpenedRecording &opened, ronny_dialect dialect, Rows &rows)
{
    recording::TimedDecoder decoder(dialect);
    std::vector<recording::TimedEvent> events;
    const auto writeRows = [&] {
        std::string text;
        for (const recording::TimedEvent &timed : events)
            rows.add(timed, text);
        events.clear();
        writeOut(text);
    };
    writeOut(Rows::header());
    recording::Record record;
    while (!outputFailed() && opened.stream->next(record)) { // nothing more can be written after a failure
        decoder.feed(record, events);
        writeRows();
    }
    decoder.finish(events);
    writeRows();
    return finishOutput("export");
}

} // namespace

int runExport(const std::vector<std::string> &args)
{
    if (const auto status = answerHelp(args, "export", kExportUsage))
        return *status;
    auto parsed = parseExportArgs(args);
    if (!parsed)
        return 2;
    auto opened = openRecording("export", parsed->file);
    if (!opened)
        return 1;
    if (parsed->track) {
        // As the station replays it: the recording's dialect, and speeds
        // checked for bytes that crossed a wire.
        const auto &header = opened->stream->parser().header();
        const ronny_dialect dialect = parsed->dialect.value_or(header ? header->dialect() : RONNY_DIALECT_STANDARD);
        TrackRows rows(header && header->crossedAWire());
        if (!exportRows(*opened, dialect, rows))
            return 1;
        std::fprintf(stderr, "ronny export: %zu rows, %llu messages refused as impossible\n", rows.rows(),
                     static_cast<unsigned long long>(rows.suspect()));
    } else {
        CsvRows rows;
        if (!exportRows(*opened, parsed->dialect.value_or(RONNY_DIALECT_STANDARD), rows))
            return 1;
        std::fprintf(stderr, "ronny export: %zu rows\n", rows.rows());
    }
    return reportDamage("export", opened->input->name(), *opened->stream) ? 0 : 1;
}

} // namespace ronny::cli
