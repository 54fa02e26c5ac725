// The report of recordings in both dialects, read from real files: a
// simulated mission recorded as this firmware sent it, and the same mission
// as a 2015 robot would have sent it (a session file whose header says
// dialect 2015, as the station writes for a 2015 robot).
#include <gtest/gtest.h>

#include <fcntl.h>
#include <unistd.h>

#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

#include "mission/recording_follow.hpp"
#include "mission/report.hpp"
#include "sim/maze_file.hpp"
#include "sim/mission_run.hpp"
#include "recording/timed_decoder.hpp"
#include "recording/writer.hpp"
#include "runscore/run_scorer.hpp"
#include "tests/mission/robot_2015_stream.hpp"

using namespace ronny;
using namespace ronny::mission;

namespace {

std::string scratchFile(const std::string &name)
{
    const std::filesystem::path dir = std::filesystem::temp_directory_path() / "ronny-mission-tests";
    std::filesystem::create_directories(dir);
    return (dir / name).string();
}

// The events, written back as bytes of one direction per time.
void writeEvents(const std::string &path, const std::vector<recording::TimedEvent> &events, const char *dialect)
{
    recording::SessionHeader header;
    header.link = "serial";
    header.linkSettings = {{"port", "test"}, {"dialect", dialect}};
    recording::Writer writer(path, header, recording::Writer::Mode::Replace);
    for (std::size_t i = 0; i < events.size();) {
        const uint64_t timeUs = events[i].timeUs;
        std::vector<uint8_t> bytes;
        for (; i < events.size() && events[i].timeUs == timeUs; ++i)
            bytes.insert(bytes.end(), events[i].event.frame.begin(), events[i].event.frame.end());
        writer.appendAt(recording::Direction::Received, timeUs, bytes.data(), bytes.size());
    }
    writer.close();
}

Report reportOf(const std::string &path)
{
    const int fd = ::open(path.c_str(), O_RDONLY);
    EXPECT_GE(fd, 0) << path;
    recording::RecordStream stream(recording::RecordStream::readingDescriptor(fd));
    MissionTracker tracker;
    runscore::RunScorer scorer;
    const FollowedRecording followed = followRecording(stream, tracker, std::nullopt,
                                                       [&scorer](const recording::TimedEvent &event) { scorer.apply(event); });
    ::close(fd);
    scorer.finish();
    return buildReport(tracker, scorer, followed, path, "test");
}

class RecordingReport : public ::testing::Test {
protected:
    void SetUp() override
    {
        const auto read = sim::readMazeFile(std::string(RONNY_MAZE_DIR) + "/06-loop.txt");
        ASSERT_TRUE(read.maze);
        run = sim::runMission(*read.maze, {});
        ASSERT_TRUE(run.report.completed);
        recording::TimedDecoder decoder(RONNY_DIALECT_STANDARD);
        for (const sim::TimedChunk &chunk : run.chunks) {
            recording::Record record;
            record.timeUs = static_cast<uint64_t>(chunk.at / sim::kMicrosecond);
            record.bytes = chunk.bytes;
            decoder.feed(record, standard);
        }
    }
    sim::MissionRun run;
    std::vector<recording::TimedEvent> standard;
};

TEST_F(RecordingReport, TheStandardDialectReportsThePhasesTheRobotSent)
{
    const std::string path = scratchFile("standard.ronnyrec");
    writeEvents(path, standard, "standard");
    const Report report = reportOf(path);
    EXPECT_EQ(report.outcome(), "completed");
    EXPECT_EQ(report.phaseSource, PhaseSource::Reported);
    EXPECT_EQ(report.dialect, RONNY_DIALECT_STANDARD);
    ASSERT_TRUE(report.mappingTimeS && report.rescueTimeS);
    EXPECT_NEAR(*report.mappingTimeS, run.report.mappingTimeS, 0.1);
    EXPECT_NEAR(*report.rescueTimeS, run.report.rescueTimeS, 0.1);
    EXPECT_FALSE(report.firmwareVersion) << "a serial robot does not say";
    const nlohmann::json json = nlohmann::json::parse(reportJson(report));
    EXPECT_EQ(json["dialect"], "standard");
    EXPECT_EQ(json["phases"][0]["source"], "reported");
}

TEST_F(RecordingReport, The2015DialectReportsInferredPhasesAndTheSameMission)
{
    const std::string path = scratchFile("robot-2015.ronnyrec");
    writeEvents(path, mission::test::as2015Robot(standard), "2015");
    const Report report = reportOf(path);
    EXPECT_EQ(report.dialect, RONNY_DIALECT_2015) << "from the header";
    EXPECT_EQ(report.outcome(), "completed");
    EXPECT_EQ(report.phaseSource, PhaseSource::Inferred);
    ASSERT_TRUE(report.mappingTimeS && report.rescueTimeS);
    EXPECT_NEAR(*report.mappingTimeS, run.report.mappingTimeS, 0.5);
    EXPECT_NEAR(*report.rescueTimeS, run.report.rescueTimeS, 0.5);
    EXPECT_EQ(report.decoderErrors, 0);
    const nlohmann::json json = nlohmann::json::parse(reportJson(report));
    EXPECT_EQ(json["dialect"], "2015");
    ASSERT_GE(json["phases"].size(), 8u);
    for (const auto &phase : json["phases"])
        EXPECT_EQ(phase["source"], "inferred");
    EXPECT_TRUE(json["regulator"].is_null()) << "the 2015 robot reports no settings";
}

// The scored test run (issue 26) is part of the report: the wall-following
// error over the mission's straights, as the run scorer finds it in the
// events the simulated robot sent (before they were written and read back).
TEST_F(RecordingReport, TheReportScoresTheWallFollowingOfTheRecordedRun)
{
    const std::string path = scratchFile("scored.ronnyrec");
    writeEvents(path, standard, "standard");
    const Report report = reportOf(path);
    runscore::RunScorer direct;
    direct.apply(standard);
    direct.finish();
    ASSERT_GT(direct.total().stretches(), 0) << "a completed mission drives straights";
    EXPECT_EQ(report.wallFollowing.stretches(), direct.total().stretches());
    EXPECT_EQ(report.wallFollowing.samples(), direct.total().samples());
    EXPECT_DOUBLE_EQ(report.wallFollowing.rmsMm(), direct.total().rmsMm());
    EXPECT_EQ(report.wallFollowing.peakMm(), direct.total().peakMm());
    const nlohmann::json json = nlohmann::json::parse(reportJson(report));
    const auto &wall = json["wall_following"];
    ASSERT_TRUE(wall.is_object());
    EXPECT_EQ(wall["straights"], direct.total().stretches());
    EXPECT_NEAR(wall["rms_mm"].get<double>(), direct.total().rmsMm(), 0.05);
    EXPECT_EQ(wall["peak_mm"], direct.total().peakMm());
    ASSERT_EQ(wall["by_regulator"].size(), 1u) << "the simulated robot runs one setting";
    EXPECT_EQ(wall["by_regulator"][0]["kp"], json["regulator"]["kp"]);
    EXPECT_EQ(wall["by_regulator"][0]["straights"], direct.total().stretches());
    EXPECT_NE(reportText(report).find("wall following:   RMS "), std::string::npos) << reportText(report);
}

// A session with no straight driven reports no wall following (null), not
// a score of zero.
TEST_F(RecordingReport, ARecordingWithoutStraightsHasNoWallFollowingScore)
{
    const std::string path = scratchFile("no-straights.ronnyrec");
    std::vector<recording::TimedEvent> start(standard.begin(), standard.begin() + 5);
    writeEvents(path, start, "standard");
    const Report report = reportOf(path);
    EXPECT_EQ(report.wallFollowing.samples(), 0);
    const nlohmann::json json = nlohmann::json::parse(reportJson(report));
    EXPECT_TRUE(json["wall_following"].is_null());
    EXPECT_NE(reportText(report).find("wall following:   no straight scored"), std::string::npos) << reportText(report);
}

// The observer sees every event of the file, in order, each once the
// tracker took it: the events are the ones written, and the tracker's phase
// at each reported phase message is that message's phase.
TEST_F(RecordingReport, TheObserverSeesEveryEventInOrderAfterTheTracker)
{
    const std::string path = scratchFile("observed.ronnyrec");
    writeEvents(path, standard, "standard");
    const int fd = ::open(path.c_str(), O_RDONLY);
    ASSERT_GE(fd, 0) << path;
    recording::RecordStream stream(recording::RecordStream::readingDescriptor(fd));
    MissionTracker tracker;
    std::vector<recording::TimedEvent> seen;
    int phaseMessages = 0;
    const FollowedRecording followed = followRecording(stream, tracker, std::nullopt,
                                                       [&](const recording::TimedEvent &event) {
        seen.push_back(event);
        EXPECT_EQ(tracker.latestUs(), event.timeUs);
        if (!event.event.isError && ronny::idOf(event.event.message) == RONNY_MSG_MISSION_PHASE) {
            ++phaseMessages;
            const auto &fields = ronny::as<RONNY_MSG_MISSION_PHASE>(event.event.message);
            EXPECT_EQ(phaseOfByte(fields.phase), tracker.phase());
        }
    });
    ::close(fd);
    EXPECT_FALSE(followed.readFailed);
    ASSERT_EQ(seen.size(), standard.size());
    for (std::size_t i = 0; i < seen.size(); ++i) {
        EXPECT_EQ(seen[i].timeUs, standard[i].timeUs) << i;
        EXPECT_EQ(seen[i].event.frame, standard[i].event.frame) << i;
    }
    EXPECT_GE(phaseMessages, 8) << "idle .. done, every phase reported";
}

} // namespace
