// `ronny report FILE --png OUT --pdf OUT`, as a user runs it, with no
// display (the command makes its own offscreen QGuiApplication): the PNG is
// the page's size and shows the path driven exactly at the squares the maze
// file lets the robot drive on (the truth: the maze, and the robot must
// have driven every square of a maze without junctions), the PDF is one
// page; a cut or damaged recording still gives its pages; an output that
// cannot be written is a clear error with exit status 1.
#include <gtest/gtest.h>

#include <QColor>
#include <QImage>
#include <cstdlib>
#include <fcntl.h>
#include <string>
#include <unistd.h>

#include <nlohmann/json.hpp>

#include "recording/record_stream.hpp"
#include "report_page/page_layout.hpp"
#include "report_page/recording_report.hpp"
#include "report_page/report_painter.hpp"
#include "sim/maze_file.hpp"
#include "sim/robot_frame.hpp"
#include "tests/cli/ronny_command.hpp"
#include "tests/support/process_runner.hpp"
#include "tests/support/recording_files.hpp"

using ronny::recording::testing::readBytes;
using ronny::recording::testing::scratchDirectory;
using ronny::recording::testing::writeBytes;
using ronny::test::contains;
using ronny::test::kRonny;
using ronny::test::ProcessResult;
using ronny::test::runProcess;

namespace {

const std::string kTurnsMaze = std::string(RONNY_MAZES_DIR) + "/02-turns.txt";

// The report as the command computes it (no pictures: no fonts needed).
ronny::report_page::RecordingReport reportOfFile(const std::string &path)
{
    const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
    EXPECT_GE(fd, 0) << path;
    ronny::recording::RecordStream stream(ronny::recording::RecordStream::readingDescriptor(fd));
    ronny::report_page::RecordingReport made = ronny::report_page::reportOfRecording(stream, path, {}, "test");
    ::close(fd);
    return made;
}

// Runs `ronny report` the way a terminal without a display would.
ProcessResult reportWithoutDisplay(const std::vector<std::string> &args)
{
    ::unsetenv("DISPLAY");
    ::unsetenv("WAYLAND_DISPLAY");
    ::unsetenv("QT_QPA_PLATFORM");
    std::vector<std::string> argv = {kRonny, "report"};
    argv.insert(argv.end(), args.begin(), args.end());
    return runProcess(argv);
}

bool isPathColour(QRgb pixel)
{
    const QColor path = ronny::report_page::kDrivenPathColour;
    return std::abs(qRed(pixel) - path.red()) < 40 && std::abs(qGreen(pixel) - path.green()) < 40 &&
           std::abs(qBlue(pixel) - path.blue()) < 40;
}

// Whether the path colour is within the middle 70 % of a square on the page.
bool pathInSquare(const QImage &page, const QRectF &square)
{
    const QRectF middle = square.adjusted(square.width() * 0.15, square.height() * 0.15, -square.width() * 0.15,
                                          -square.height() * 0.15);
    for (int y = static_cast<int>(middle.top()); y < static_cast<int>(middle.bottom()); ++y) {
        for (int x = static_cast<int>(middle.left()); x < static_cast<int>(middle.right()); ++x) {
            if (isPathColour(page.pixel(x, y)))
                return true;
        }
    }
    return false;
}

int pdfPages(const std::vector<uint8_t> &bytes)
{
    const std::string text(bytes.begin(), bytes.end());
    int pages = 0;
    for (std::size_t at = text.find("/Type /Page"); at != std::string::npos; at = text.find("/Type /Page", at + 1))
        pages += text.compare(at, 12, "/Type /Pages") != 0 ? 1 : 0;
    return pages;
}

std::string recordTurnsMission(const std::string &dir)
{
    const std::string record = dir + "/mission.ronnyrec";
    const ProcessResult mission = runProcess({kRonny, "mission", "--maze", kTurnsMaze, "--record", record});
    EXPECT_EQ(mission.exitStatus, 0) << mission.err;
    return record;
}

} // namespace

TEST(CliReportPage, ThePngShowsThePathOnTheSquaresTheRobotDroveAndThePdfIsOnePage)
{
    const std::string dir = scratchDirectory("report_page_png");
    const std::string record = recordTurnsMission(dir);
    const ProcessResult report = reportWithoutDisplay({record, "--png", dir + "/a.png", "--pdf", dir + "/b.pdf"});
    ASSERT_EQ(report.exitStatus, 0) << report.err;
    EXPECT_TRUE(report.out.empty()) << report.out;
    EXPECT_TRUE(report.err.empty()) << report.err;

    const QImage page(QString::fromStdString(dir + "/a.png"), "PNG");
    ASSERT_FALSE(page.isNull());
    EXPECT_EQ(page.size(), ronny::report_page::kPageSize);
    EXPECT_EQ(page.pixel(5, 5), qRgb(255, 255, 255)) << "paper";

    // 02-turns.txt is one corridor without junctions: a completed mission
    // drove every square of it, and no other.
    const auto maze = ronny::sim::readMazeFile(kTurnsMaze).maze;
    ASSERT_TRUE(maze.has_value());
    const ronny::sim::RobotFrame robotFrame(*maze);
    const ronny::report_page::RecordingReport made = reportOfFile(record);
    ASSERT_TRUE(made.report.mission.has_value());
    const ronny::report_page::MapFrame frame = ronny::report_page::mapFrameOf(*made.report.mission);
    int driven = 0, notDriven = 0;
    for (int x = frame.squares.left(); x <= frame.squares.right(); ++x) {
        for (int y = frame.squares.top(); y <= frame.squares.bottom(); ++y) {
            const bool drivable = maze->drivable(robotFrame.toSquare({x, y}));
            const QRectF square = frame.square(x, y);
            ASSERT_TRUE(ronny::report_page::kMapBox.contains(square)) << x << "," << y;
            EXPECT_EQ(pathInSquare(page, square), drivable) << "square (" << x << "," << y << ")";
            (drivable ? driven : notDriven) += 1;
        }
    }
    EXPECT_EQ(driven, static_cast<int>(maze->drivableSquares().size()));
    EXPECT_GT(notDriven, driven);
    // And the path colour is nowhere outside the map.
    for (int y = 0; y < page.height(); y += 3) {
        for (int x = 0; x < page.width(); x += 3) {
            if (!ronny::report_page::kMapBox.contains(QPointF(x, y))) {
                ASSERT_FALSE(isPathColour(page.pixel(x, y))) << "at " << x << "," << y;
            }
        }
    }

    const std::vector<uint8_t> pdf = readBytes(dir + "/b.pdf");
    ASSERT_GT(pdf.size(), 1000u);
    EXPECT_EQ(std::string(pdf.begin(), pdf.begin() + 5), "%PDF-");
    EXPECT_EQ(pdfPages(pdf), 1);
}

TEST(CliReportPage, ACutOrDamagedRecordingStillGivesItsPages)
{
    const std::string dir = scratchDirectory("report_page_bad");
    std::vector<uint8_t> bytes = readBytes(recordTurnsMission(dir));
    std::vector<uint8_t> damaged = bytes;
    std::fill(damaged.begin() + damaged.size() / 3, damaged.begin() + damaged.size() / 3 + 40, uint8_t{0xA5});
    writeBytes(dir + "/damaged.ronnyrec", damaged);
    bytes.resize(bytes.size() / 2);
    writeBytes(dir + "/cut.ronnyrec", bytes);
    for (const char *name : {"cut", "damaged"}) {
        SCOPED_TRACE(name);
        const std::string base = dir + "/" + name;
        const ProcessResult report =
            reportWithoutDisplay({base + ".ronnyrec", "--png", base + ".png", "--pdf", base + ".pdf", "--json"});
        ASSERT_EQ(report.exitStatus, 0) << report.err;
        const nlohmann::json json = nlohmann::json::parse(report.out);
        const QImage page(QString::fromStdString(base + ".png"), "PNG");
        EXPECT_EQ(page.size(), ronny::report_page::kPageSize);
        EXPECT_EQ(pdfPages(readBytes(base + ".pdf")), 1);
        if (std::string(name) == "cut") {
            EXPECT_EQ(json["result"], "incomplete");
        } else {
            ASSERT_FALSE(json["damage"].empty());
            EXPECT_TRUE(contains(report.err, "damaged at byte")) << report.err;
        }
    }
}

TEST(CliReportPage, AnOutputThatCannotBeWrittenIsAClearError)
{
    const std::string dir = scratchDirectory("report_page_unwritable");
    const std::string record = recordTurnsMission(dir);
    const std::string missing = dir + "/no-such-folder/a.png";
    const ProcessResult png = reportWithoutDisplay({record, "--png", missing});
    EXPECT_EQ(png.exitStatus, 1);
    EXPECT_TRUE(contains(png.err, "ronny report: " + missing + ": cannot be written")) << png.err;

    // A folder where the PDF should go: the PNG is still written.
    const ProcessResult pdf = reportWithoutDisplay({record, "--png", dir + "/ok.png", "--pdf", dir});
    EXPECT_EQ(pdf.exitStatus, 1);
    EXPECT_TRUE(contains(pdf.err, "ronny report: " + dir + ": cannot be written")) << pdf.err;
    EXPECT_FALSE(QImage(QString::fromStdString(dir + "/ok.png"), "PNG").isNull());

    EXPECT_EQ(reportWithoutDisplay({record, "--png"}).exitStatus, 2);
}
