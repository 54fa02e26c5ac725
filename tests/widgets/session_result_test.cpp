// The session list's result column against a truth it does not compute: a
// whole simulated mission, recorded as the station records a robot, whose
// completion and score the simulator's judge measured from the world (the
// robot's true position crossing the start line), and the same mission cut
// by the robot's mode switch, which must read as aborted, not as completed.
#include <QRegularExpression>
#include <QTemporaryDir>
#include <gtest/gtest.h>

#include "recording/writer.hpp"
#include "sim/maze_file.hpp"
#include "sim/mission_run.hpp"
#include "sim/simulation.hpp"
#include "tests/support/robot_frames.hpp"
#include "widgets/session_result.hpp"

using namespace ronny;
using namespace ronny::widgets;

namespace {

uint64_t microsecondsOf(sim::SimTime at) { return static_cast<uint64_t>(at / sim::kMicrosecond); }

// The run's bytes as the station writes a serial robot's session, up to
// (not including) the chunk at `cutAtUs`; then `last` at that time.
void writeRunSession(const QString &path, const sim::MissionRun &run, uint64_t cutAtUs = UINT64_MAX,
                     const QByteArray &last = {})
{
    recording::SessionHeader header;
    header.link = "serial";
    recording::Writer writer(path.toStdString(), header, recording::Writer::Mode::Replace);
    for (const sim::TimedChunk &chunk : run.chunks) {
        const uint64_t timeUs = microsecondsOf(chunk.at);
        if (timeUs >= cutAtUs) {
            break;
        }
        ASSERT_TRUE(writer.appendAt(recording::Direction::Received, timeUs, chunk.bytes.data(), chunk.bytes.size()));
    }
    if (!last.isEmpty()) {
        ASSERT_TRUE(writer.appendAt(recording::Direction::Received, cutAtUs,
                                    reinterpret_cast<const uint8_t *>(last.constData()),
                                    static_cast<std::size_t>(last.size())));
    }
    writer.close();
}

class SessionResultOfMission : public ::testing::Test {
protected:
    static void SetUpTestSuite()
    {
        const auto read = sim::readMazeFile(std::string(RONNY_MAZE_DIR) + "/06-loop.txt");
        ASSERT_TRUE(read.maze);
        run_ = new sim::MissionRun(sim::runMission(*read.maze, {}));
        ASSERT_TRUE(run_->report.completed) << sim::missionReportText(run_->report);
    }
    static void TearDownTestSuite()
    {
        delete run_;
        run_ = nullptr;
    }
    static sim::MissionRun *run_;
    QTemporaryDir dir;
};

sim::MissionRun *SessionResultOfMission::run_ = nullptr;

TEST_F(SessionResultOfMission, ACompletedMissionShowsCompletedWithTheJudgesScore)
{
    const QString path = dir.filePath(QStringLiteral("completed.ronnyrec"));
    writeRunSession(path, *run_);
    const SessionResult result = readSessionResult(path);
    ASSERT_TRUE(result.mission);
    EXPECT_EQ(*result.mission, mission::MissionResult::Completed);
    ASSERT_TRUE(result.scoreS);
    // The station times the mission from the messages; the simulator's judge
    // from the world. They agree to the inference's bound (docs/mission.md).
    EXPECT_NEAR(*result.scoreS, run_->report.totalTimeS, 1.0);
    const QRegularExpressionMatch shown =
        QRegularExpression(QStringLiteral("^completed (\\d+\\.\\d) s, KP \\d+, KD \\d+, trim -?\\d+, RMS \\d+\\.\\d mm$"))
            .match(result.text());
    ASSERT_TRUE(shown.hasMatch()) << result.text().toStdString();
    EXPECT_NEAR(shown.captured(1).toDouble(), run_->report.totalTimeS, 1.0);
    EXPECT_TRUE(result.explanation().contains(QStringLiteral("Mission: completed"))) << result.explanation().toStdString();
}

// The simulated robot's own switch goes to manual 20 s into the mission: its
// control unit stops the mission and says so, as the real one would.
TEST(SessionResultOfSwitchedMission, AMissionStoppedByTheModeSwitchShowsAbortedAndNoScore)
{
    const auto read = sim::readMazeFile(std::string(RONNY_MAZE_DIR) + "/06-loop.txt");
    ASSERT_TRUE(read.maze);
    sim::Simulation robot(*read.maze);
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("aborted.ronnyrec"));
    {
        recording::SessionHeader header;
        header.link = "serial";
        recording::Writer writer(path.toStdString(), header, recording::Writer::Mode::Replace);
        const auto runFor = [&](sim::SimTime duration) {
            for (const sim::SimTime end = robot.now() + duration; robot.now() < end;) {
                robot.step(10 * sim::kMillisecond);
                const std::vector<uint8_t> bytes = robot.pcRead();
                if (!bytes.empty()) {
                    ASSERT_TRUE(writer.appendAt(recording::Direction::Received, microsecondsOf(robot.now()),
                                                bytes.data(), bytes.size()));
                }
            }
        };
        runFor(500 * sim::kMillisecond);
        robot.pressStart();
        runFor(20 * sim::kSecond);
        ASSERT_FALSE(robot.missionStopped()) << "still exploring at 20 s";
        robot.setMode(sim::RobotMode::Manual);
        runFor(2 * sim::kSecond);
        writer.close();
    }
    const SessionResult result = readSessionResult(path);
    ASSERT_TRUE(result.mission);
    EXPECT_EQ(*result.mission, mission::MissionResult::Aborted);
    EXPECT_FALSE(result.scoreS);
    EXPECT_TRUE(result.text().startsWith(QStringLiteral("aborted: manual switch, KP "))) << result.text().toStdString();
}

TEST_F(SessionResultOfMission, ARecordingThatEndsDuringTheMissionIsIncomplete)
{
    const QString path = dir.filePath(QStringLiteral("incomplete.ronnyrec"));
    writeRunSession(path, *run_, microsecondsOf(run_->chunks.back().at) / 2);
    const SessionResult result = readSessionResult(path);
    ASSERT_TRUE(result.mission);
    EXPECT_EQ(*result.mission, mission::MissionResult::Running);
    EXPECT_TRUE(result.text().startsWith(QStringLiteral("incomplete, KP "))) << result.text().toStdString();
}

} // namespace
