// `ronny report FILE [--png OUT] [--pdf OUT] [--json]`: the mission report of a recording, computed
// by the station's own mission logic (ronny::mission, docs/mission.md): the
// phases with their times, mapping, rescue and total time by the
// competition rules, collisions, the package, the distance driven, the
// regulator settings in force, the versions, and the timeline. A recording
// that ends during the mission reports "incomplete" with what is known; a
// damaged one reports what could be read and where the damage is.
//
// The judge's own counts go in as options (manual corrections, the
// package's distance from the goal, a package loaded by hand). The report as
// a picture (PNG, PDF) is drawn from the same mission::Report.
#include <QGuiApplication>
#include <QString>
#include <charconv>
#include <cstdio>
#include <optional>
#include <string>
#include <vector>

#include "cli/help_argument.hpp"
#include "cli/output.hpp"
#include "cli/recording_input.hpp"
#include "cli/stream_args.hpp"
#include "mission/report.hpp"
#include "report_page/recording_report.hpp"
#include "report_page/report_files.hpp"
#include "sim/maze_file.hpp"
#include "version/ronny_version.h"

namespace ronny::cli {
namespace {

constexpr const char *kReportUsage =
    "usage: ronny report FILE|- [--json] [--png OUT] [--pdf OUT] [--dialect standard|2015]\n"
    "                    [--manual-corrections N] [--package-outside-cm CM] [--loaded-by-hand]\n"
    "  --json                   one JSON object (the keys: docs/mission.md)\n"
    "  --png OUT, --pdf OUT     the report as one page: a PNG (A4 at 150 dpi), a one-page A4 PDF\n"
    "  --dialect                the robot's dialect, when the recording does not say\n"
    "  --manual-corrections N   the judge counted N manual corrections of the direction (+1 min each)\n"
    "  --package-outside-cm CM  the judge measured the package CM outside the goal (+30 s per cm)\n"
    "  --loaded-by-hand         the package was put into the claw by hand (no 30 s bonus)\n";

struct ReportArgs {
    std::string file;
    bool json = false;
    std::string png;
    std::string pdf;
    std::optional<ronny_dialect> dialect;
    mission::JudgeInputs judge;
};

std::optional<ReportArgs> reportUsage(const std::string &why)
{
    std::fprintf(stderr, "ronny report: %s\n%s", why.c_str(), kReportUsage);
    return std::nullopt;
}

template <typename Number> std::optional<Number> numberOf(const std::string &text, Number low, Number high)
{
    Number value{};
    const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
    if (error != std::errc() || end != text.data() + text.size() || value < low || value > high)
        return std::nullopt;
    return value;
}

std::optional<ReportArgs> parseReportArgs(const std::vector<std::string> &args)
{
    ReportArgs parsed;
    for (std::size_t i = 0; i < args.size(); ++i) {
        const std::string &arg = args[i];
        if (arg == "--json") {
            parsed.json = true;
            continue;
        }
        if (arg == "--loaded-by-hand") {
            parsed.judge.packageLoadedByHand = true;
            continue;
        }
        if (arg == "--dialect" || arg == "--manual-corrections" || arg == "--package-outside-cm" || arg == "--png" ||
            arg == "--pdf") {
            if (i + 1 >= args.size() || args[i + 1].empty())
                return reportUsage(arg + " needs a value");
            const std::string &value = args[++i];
            if (arg == "--png" || arg == "--pdf") {
                (arg == "--png" ? parsed.png : parsed.pdf) = value;
            } else if (arg == "--dialect") {
                parsed.dialect = parseDialect(value);
                if (!parsed.dialect)
                    return reportUsage("unknown dialect \"" + value + "\"");
            } else if (arg == "--manual-corrections") {
                const auto count = numberOf<int>(value, 0, 1000);
                if (!count)
                    return reportUsage("--manual-corrections must be a whole number 0..1000, not \"" + value + "\"");
                parsed.judge.manualCorrections = *count;
            } else {
                const auto cm = numberOf<int>(value, 0, 100000);
                if (!cm)
                    return reportUsage("--package-outside-cm must be a whole number of cm, not \"" + value + "\"");
                parsed.judge.packageOutsideGoalCm = *cm;
            }
            continue;
        }
        if (arg.size() > 1 && arg[0] == '-')
            return reportUsage("unknown option " + arg);
        if (!parsed.file.empty())
            return reportUsage("only one FILE may be given");
        parsed.file = arg;
    }
    if (parsed.file.empty())
        return reportUsage("FILE is missing");
    return parsed;
}

// The simulator's recordings name their maze: its drivable squares are the
// "of" of the squares explored, counted as `ronny mission` counts them.
std::optional<int> drivableSquaresOfRecordedMaze(recording::RecordStream &stream)
{
    const auto &header = stream.parser().header();
    if (!header || header->link != "simulator")
        return std::nullopt;
    const std::optional<std::string> path = header->setting("maze");
    if (!path)
        return std::nullopt;
    const sim::MazeReadResult read = sim::readMazeFile(*path);
    if (!read.maze)
        return std::nullopt;
    return read.maze->explorableSquares();
}

// Qt's own chatter (a missing runtime folder, font fallbacks) is not the
// command's to tell; its errors it says itself. Qt's critical messages stay.
void quietQtMessages(QtMsgType type, const QMessageLogContext &, const QString &message)
{
    if (type == QtCriticalMsg || type == QtFatalMsg)
        std::fprintf(stderr, "ronny report: Qt: %s\n", message.toLocal8Bit().constData());
}

// Draws the page into the files asked for; false (after saying why) when
// one could not be written.
bool writeReportPages(const ReportArgs &args, const report_page::RecordingReport &made)
{
    // Fonts need a QGuiApplication; the command needs no display.
    if (qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM"))
        qputenv("QT_QPA_PLATFORM", "offscreen");
    qInstallMessageHandler(quietQtMessages);
    int argc = 1;
    char name[] = "ronny";
    char *argv[] = {name, nullptr};
    QGuiApplication application(argc, argv);
    bool written = true;
    QString error;
    if (!args.png.empty()) {
        report_page::PaintedPage painted;
        const QImage page = report_page::reportImage(made.report, made.path, &painted);
        if (!report_page::writeReportPng(page, QString::fromStdString(args.png), &error)) {
            std::fprintf(stderr, "ronny report: %s\n", error.toLocal8Bit().constData());
            written = false;
        } else if (painted.textsCut > 0) {
            std::fprintf(stderr, "ronny report: %s: %d texts did not fit the page\n", args.png.c_str(), painted.textsCut);
        }
    }
    if (!args.pdf.empty() &&
        !report_page::writeReportPdf(made.report, made.path, QString::fromStdString(args.pdf), &error)) {
        std::fprintf(stderr, "ronny report: %s\n", error.toLocal8Bit().constData());
        written = false;
    }
    return written;
}

} // namespace

int runReport(const std::vector<std::string> &args)
{
    if (const auto status = answerHelp(args, "report", kReportUsage))
        return *status;
    const auto parsed = parseReportArgs(args);
    if (!parsed)
        return 2;
    auto opened = openRecording("report", parsed->file);
    if (!opened)
        return 1;
    report_page::ReportInputs inputs;
    inputs.judge = parsed->judge;
    inputs.squaresDrivable = drivableSquaresOfRecordedMaze(*opened->stream);
    inputs.dialect = parsed->dialect;
    const report_page::RecordingReport made =
        report_page::reportOfRecording(*opened->stream, opened->input->name(), inputs, RONNY_VERSION);
    const bool pictures = !parsed->png.empty() || !parsed->pdf.empty();
    const bool pages = !pictures || writeReportPages(*parsed, made);
    // With pictures asked for, the words only when asked for too (--json).
    if (parsed->json || !pictures)
        writeOut(parsed->json ? mission::reportJson(made.report) + "\n" : mission::reportText(made.report));
    if (!finishOutput("report"))
        return 1;
    const bool read = reportDamage("report", opened->input->name(), *opened->stream);
    return read && pages ? 0 : 1;
}

} // namespace ronny::cli
