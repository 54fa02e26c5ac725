// `ronny report FILE --json` against `ronny mission --json`: for a recording
// made with `ronny mission --record`, the report (the station's mission
// logic on what the PC received) and the simulator's judge (who watches the
// true pose) must agree: the same completed flag, mapping, rescue and total
// time within 0.1 s. Every bundled maze, and generated mazes (seeds 1-2 in
// the sanitizer build, 1-10 in the release build's tests). And bad input:
// a recording cut during the mission reports "incomplete" with what is
// known; a damaged one reports as far as it can read, saying where the
// damage is; nothing crashes.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "tests/support/maze_files.hpp"
#include "tests/support/process_runner.hpp"
#include "tests/support/recording_files.hpp"
#include "tests/cli/ronny_command.hpp"

using ronny::recording::testing::readBytes;
using ronny::recording::testing::scratchDirectory;
using ronny::recording::testing::writeBytes;
using ronny::test::kRonny;
using ronny::test::ProcessResult;
using ronny::test::runProcess;

namespace {

#ifdef RONNY_SANITIZED_BUILD
constexpr int kLastReportSeed = 2;
#else
constexpr int kLastReportSeed = 10;
#endif

nlohmann::json lastJsonLine(const std::string &out)
{
    const size_t end = out.find_last_not_of('\n');
    const size_t begin = out.find_last_of('\n', end);
    return nlohmann::json::parse(out.substr(begin == std::string::npos ? 0 : begin + 1, end + 1));
}

// Runs the mission with --record, then the report of the recording.
struct MissionAndReport {
    nlohmann::json mission;
    nlohmann::json report;
};

MissionAndReport missionAndReport(const std::vector<std::string> &missionArgs, const std::string &record)
{
    std::vector<std::string> argv = {kRonny, "mission"};
    argv.insert(argv.end(), missionArgs.begin(), missionArgs.end());
    argv.insert(argv.end(), {"--json", "--record", record});
    const ProcessResult mission = runProcess(argv);
    EXPECT_LE(mission.exitStatus, 1) << mission.err;
    const ProcessResult report = runProcess({kRonny, "report", record, "--json"});
    EXPECT_EQ(report.exitStatus, 0) << report.err;
    return {lastJsonLine(mission.out), lastJsonLine(report.out)};
}

void expectAgreement(const MissionAndReport &run, const std::string &name)
{
    const nlohmann::json &m = run.mission, &r = run.report;
    EXPECT_EQ(r["completed"], m["completed"]) << name << "\n" << r.dump();
    for (const char *key : {"mapping_time_s", "rescue_time_s", "total_time_s"}) {
        ASSERT_TRUE(r[key].is_number()) << name << " " << key << "\n" << r.dump();
        EXPECT_NEAR(r[key].get<double>(), m[key].get<double>(), 0.1) << name << " " << key;
    }
    EXPECT_EQ(r["result"], "completed") << name;
    EXPECT_EQ(r["phase_source"], "reported") << name;
    EXPECT_EQ(r["package_in_goal"], m["package_in_goal"]) << name;
    EXPECT_EQ(r["squares_drivable"], m["squares_drivable"]) << name;
    EXPECT_EQ(r["link"], "simulator");
    EXPECT_FALSE(r["firmware_version"].is_null());
    // The phases in the mission's order, each ending where the next begins.
    const nlohmann::json &phases = r["phases"];
    ASSERT_GE(phases.size(), 8u) << name;
    EXPECT_EQ(phases[0]["phase"], "enter_maze");
    EXPECT_EQ(phases.back()["phase"], "done");
    for (size_t i = 0; i + 1 < phases.size(); ++i)
        EXPECT_EQ(phases[i]["end_s"], phases[i + 1]["start_s"]) << name << " phase " << i;
}

TEST(CliReport, AgreesWithRonnyMissionOnEveryBundledMaze)
{
    const std::string dir = scratchDirectory("report_bundled");
    const auto mazes = ronny::test::mazeFilesIn(RONNY_MAZES_DIR);
    ASSERT_GE(mazes.size(), 12u);
    for (const auto &maze : mazes) {
        const std::string record = dir + "/" + maze.stem().string() + ".ronnyrec";
        expectAgreement(missionAndReport({"--maze", maze.string()}, record), maze.filename().string());
    }
}

TEST(CliReport, AgreesWithRonnyMissionOnGeneratedMazes)
{
    const std::string dir = scratchDirectory("report_generated");
    for (int seed = 1; seed <= kLastReportSeed; ++seed) {
        const std::string maze = dir + "/maze-" + std::to_string(seed) + ".txt";
        const ProcessResult generated = runProcess({kRonny, "maze", "generate", "--seed", std::to_string(seed)});
        ASSERT_EQ(generated.exitStatus, 0) << generated.err;
        writeBytes(maze, std::vector<uint8_t>(generated.out.begin(), generated.out.end()));
        const std::string record = dir + "/mission-" + std::to_string(seed) + ".ronnyrec";
        expectAgreement(missionAndReport({"--maze", maze, "--seed", std::to_string(seed)}, record),
                        "generated maze seed " + std::to_string(seed));
    }
}

TEST(CliReport, TheJudgesCountsGoIntoTheTotal)
{
    const std::string dir = scratchDirectory("report_judge");
    const std::string record = dir + "/mission.ronnyrec";
    const MissionAndReport run =
        missionAndReport({"--maze", std::string(RONNY_MAZES_DIR) + "/02-turns.txt"}, record);
    const ProcessResult judged = runProcess({kRonny, "report", record, "--json", "--manual-corrections", "2",
                                             "--package-outside-cm", "3", "--loaded-by-hand"});
    ASSERT_EQ(judged.exitStatus, 0) << judged.err;
    const nlohmann::json j = lastJsonLine(judged.out);
    // +2 min, +90 s, and no 30 s bonus: 240 s more than the plain report.
    EXPECT_NEAR(j["total_time_s"].get<double>(), run.report["total_time_s"].get<double>() + 240.0, 0.002);
    EXPECT_DOUBLE_EQ(j["penalties_s"].get<double>(), 210.0);
    EXPECT_DOUBLE_EQ(j["bonus_s"].get<double>(), 0.0);
    EXPECT_EQ(runProcess({kRonny, "report", record, "--manual-corrections", "x"}).exitStatus, 2);
}

// A recording of one mission, to cut and damage.
std::vector<uint8_t> recordedMission(const std::string &record)
{
    const ProcessResult mission = runProcess(
        {kRonny, "mission", "--maze", std::string(RONNY_MAZES_DIR) + "/02-turns.txt", "--record", record});
    EXPECT_EQ(mission.exitStatus, 0) << mission.err;
    return readBytes(record);
}

TEST(CliReport, ARecordingCutDuringTheMissionIsIncompleteWithWhatIsKnown)
{
    const std::string dir = scratchDirectory("report_cut");
    const std::vector<uint8_t> whole = recordedMission(dir + "/whole.ronnyrec");
    const nlohmann::json full = lastJsonLine(runProcess({kRonny, "report", dir + "/whole.ronnyrec", "--json"}).out);
    ASSERT_EQ(full["result"], "completed");
    // Cut at every tenth of the file: before the end of the mission each is
    // incomplete, knows the phases up to the cut, and its mapping time is
    // the full one once the cut lies after the start line was crossed.
    int incomplete = 0, mapped = 0;
    for (int tenth = 1; tenth <= 9; ++tenth) {
        const std::string cut = dir + "/cut-" + std::to_string(tenth) + ".ronnyrec";
        writeBytes(cut, std::vector<uint8_t>(whole.begin(), whole.begin() + whole.size() * tenth / 10));
        const ProcessResult report = runProcess({kRonny, "report", cut, "--json"});
        ASSERT_EQ(report.exitStatus, 0) << tenth << ": " << report.err;
        const nlohmann::json j = lastJsonLine(report.out);
        SCOPED_TRACE(tenth);
        if (j["result"] == "completed")
            continue; // the cut lies after the rescue ended (the map resend)
        EXPECT_EQ(j["result"], "incomplete");
        EXPECT_FALSE(j["completed"].get<bool>());
        EXPECT_DOUBLE_EQ(j["total_time_s"].get<double>(), 900.0);
        EXPECT_FALSE(j["phases"].empty());
        EXPECT_TRUE(j["phases"].back()["end_s"].is_null()) << "the last phase is still going on";
        ++incomplete;
        if (j["mapping_time_s"].is_number()) {
            EXPECT_DOUBLE_EQ(j["mapping_time_s"].get<double>(), full["mapping_time_s"].get<double>());
            ++mapped;
        }
        // A cut inside a record is damage at the end of the file.
        if (!j["damage"].empty()) {
            EXPECT_EQ(j["damage"].back()["offset"].get<uint64_t>() + j["damage"].back()["length"].get<uint64_t>(),
                      whole.size() * tenth / 10);
        }
    }
    EXPECT_GE(incomplete, 5);
    EXPECT_GE(mapped, 1);
}

TEST(CliReport, ADamagedRecordingReportsAsFarAsItReadsAndWhereTheDamageIs)
{
    const std::string dir = scratchDirectory("report_damaged");
    std::vector<uint8_t> bytes = recordedMission(dir + "/whole.ronnyrec");
    // Overwrite 40 bytes in the middle: a few records lost, reading resumes after them.
    const size_t at = bytes.size() / 2;
    std::fill(bytes.begin() + at, bytes.begin() + at + 40, uint8_t{0xA5});
    writeBytes(dir + "/damaged.ronnyrec", bytes);
    const ProcessResult report = runProcess({kRonny, "report", dir + "/damaged.ronnyrec", "--json"});
    ASSERT_EQ(report.exitStatus, 0) << report.err;
    const nlohmann::json j = lastJsonLine(report.out);
    ASSERT_FALSE(j["damage"].empty());
    const uint64_t offset = j["damage"][0]["offset"];
    EXPECT_LE(offset, at);
    EXPECT_GE(offset + j["damage"][0]["length"].get<uint64_t>(), at + 40);
    EXPECT_NE(report.err.find("damaged at byte " + std::to_string(offset)), std::string::npos) << report.err;
    // Where it lies in the session: on the timeline.
    const auto &events = j["events"];
    EXPECT_TRUE(std::any_of(events.begin(), events.end(), [](const nlohmann::json &e) { return e["kind"] == "damage"; }));
    EXPECT_FALSE(j["phases"].empty());
}

TEST(CliReport, WhatIsNoRecordingIsRefusedClearly)
{
    const std::string dir = scratchDirectory("report_refused");
    writeBytes(dir + "/empty.ronnyrec", {});
    writeBytes(dir + "/noise.bin", std::vector<uint8_t>(5000, 0x37));
    std::vector<uint8_t> header = recordedMission(dir + "/whole.ronnyrec");
    header.resize(20); // inside the header
    writeBytes(dir + "/header.ronnyrec", header);
    for (const char *name : {"empty.ronnyrec", "noise.bin", "header.ronnyrec", "missing.ronnyrec"}) {
        const ProcessResult report = runProcess({kRonny, "report", dir + "/" + name, "--json"});
        EXPECT_EQ(report.exitStatus, 1) << name << ": " << report.out << report.err;
        EXPECT_TRUE(report.out.empty()) << name;
        EXPECT_NE(report.err.find("ronny report:"), std::string::npos) << name << ": " << report.err;
    }
    EXPECT_EQ(runProcess({kRonny, "report"}).exitStatus, 2);
    EXPECT_EQ(runProcess({kRonny, "report", "a", "b"}).exitStatus, 2);
}

// Every cut of a small recording, and bytes flipped all over it: a report or
// a clear refusal, never a crash (the sanitizers watch).
TEST(CliReport, NoCutOrCorruptionCrashesIt)
{
    const std::string dir = scratchDirectory("report_fuzz");
    const std::vector<uint8_t> whole = recordedMission(dir + "/whole.ronnyrec");
    for (size_t step = 0; step < 12; ++step) {
        std::vector<uint8_t> bytes = whole;
        const size_t cut = whole.size() * (step + 1) / 13;
        bytes.resize(cut);
        for (size_t i = 37 * step % 101; i < bytes.size(); i += 97 + step)
            bytes[i] ^= static_cast<uint8_t>(0x5A + step);
        const std::string file = dir + "/bad-" + std::to_string(step) + ".ronnyrec";
        writeBytes(file, bytes);
        const ProcessResult report = runProcess({kRonny, "report", file, "--json"});
        EXPECT_TRUE(report.exitStatus == 0 || report.exitStatus == 1) << step << ": " << report.err;
        if (report.exitStatus == 0) {
            EXPECT_NO_THROW(lastJsonLine(report.out)) << step;
        }
    }
}

} // namespace
