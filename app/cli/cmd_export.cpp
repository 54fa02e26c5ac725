// `ronny export FILE --csv`: a recording's sensor readings as CSV (the rows:
// cli/csv_rows.hpp).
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
#include "recording/timed_decoder.hpp"

namespace ronny::cli {
namespace {

struct ExportArgs {
    std::string file;
    ronny_dialect dialect = RONNY_DIALECT_STANDARD;
};

constexpr const char *kExportUsage = "usage: ronny export FILE|- --csv [--dialect standard|2015]\n";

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
    recording::TimedDecoder decoder(parsed->dialect);
    std::vector<recording::TimedEvent> events;
    CsvRows rows;
    // Rows are written as the records are read.
    const auto writeRows = [&] {
        std::string text;
        for (const recording::TimedEvent &timed : events)
            rows.add(timed, text);
        events.clear();
        writeOut(text);
    };
    writeOut(CsvRows::header());
    recording::Record record;
    while (!outputFailed() && opened->stream->next(record)) { // nothing more can be written after a failure
        decoder.feed(record, events);
        writeRows();
    }
    decoder.finish(events);
    writeRows();
    if (!finishOutput("export"))
        return 1;
    std::fprintf(stderr, "ronny export: %zu rows\n", rows.rows());
    return reportDamage("export", opened->input->name(), *opened->stream) ? 0 : 1;
}

} // namespace ronny::cli
