// The station maps what the IR sensors see in manual mode (the robot reports
// no map then): the simulated robot driven through the corners of a bundled
// maze, what it sent fed to the station's models as a link would, and the
// walls the map shows compared with the maze file.
#include <gtest/gtest.h>

#include <cstdio>
#include <set>
#include <utility>

#include "tests/support/in_process_robot.hpp"
#include "tests/support/manual_route.hpp"
#include "model/station_models.hpp"
#include "protocol/ronny_message.hpp"
#include "sim/robot_frame.hpp"

using namespace ronny::model;
using namespace ronny::pose::test;

namespace {

// What the robot sent, chunk by chunk, into the models.
void feed(StationModels &models, const std::vector<Chunk> &chunks)
{
    ronny::Decoder decoder;
    for (const Chunk &chunk : chunks) {
        std::vector<ronny::recording::TimedEvent> batch;
        for (ronny::Event &event : decoder.feed(chunk.bytes)) {
            batch.push_back({ronny::recording::Direction::Received, static_cast<uint64_t>(chunk.timeS * 1e6),
                             std::move(event)});
        }
        models.apply(std::move(batch));
    }
}

} // namespace

TEST(IrMapping, TheWallsBesideAManualRouteAreSeenAndNoneWhereThereIsNone)
{
    const ronny::sim::Maze maze = bundledMaze("02-turns.txt");
    InProcessRobot robot(maze, ronny::sim::RobotMode::Manual, std::string(RONNY_TEST_OUTPUT_DIR) + "/ir_mapping_truth.csv");
    const RouteResult route = driveThroughTheTurns(robot);
    ASSERT_TRUE(route.completed) << "the route's move \"" << route.failure << "\" did not end";
    const std::vector<TruthSample> truth = robot.truthSamples();
    EXPECT_EQ(truth.back().collisions, 0);

    StationModels models;
    models.setPlausibilityChecked(false); // the robot in this process, as the station's own simulator
    feed(models, robot.chunks());
    ASSERT_EQ(models.robot().mode(), RobotMode::Manual);
    const MapModel &map = models.map();

    // The squares the robot drove through, and the maze's walls beside them.
    const ronny::sim::RobotFrame frame(maze);
    const auto isWall = [&](QPoint cell) {
        return !maze.drivable(frame.toSquare(ronny::sim::MapCoordinate{cell.x(), cell.y()}));
    };
    std::set<std::pair<int, int>> driven, beside;
    for (const TruthSample &sample : truth) {
        const ronny::pose::MapSquare square = ronny::pose::squareAt(sample.pose.xMm, sample.pose.yMm);
        driven.insert({square.x, square.y});
    }
    for (const auto &[x, y] : driven) {
        for (const QPoint step : {QPoint(1, 0), QPoint(-1, 0), QPoint(0, 1), QPoint(0, -1)}) {
            const QPoint next = QPoint(x, y) + step;
            if (isWall(next))
                beside.insert({next.x(), next.y()});
        }
    }
    int seen = 0;
    for (const auto &[x, y] : beside)
        seen += map.seenWall(QPoint(x, y)) ? 1 : 0;
    std::vector<QPoint> wrong;
    for (int x = 0; x < MapModel::kSize; ++x) {
        for (int y = 0; y < MapModel::kSize; ++y) {
            if (map.seenWall(QPoint(x, y)) && !isWall(QPoint(x, y)))
                wrong.push_back(QPoint(x, y));
        }
    }
    std::printf("manual mapping of 02-turns: %zu squares driven, %d of %zu walls beside them seen (%.0f %%), %d "
                "walls seen in all, %zu where the maze has none\n",
                driven.size(), seen, beside.size(), 100.0 * seen / static_cast<double>(beside.size()),
                map.seenWallCount(), wrong.size());
    EXPECT_GE(driven.size(), 14u);
    EXPECT_GE(seen * 10, static_cast<int>(beside.size()) * 9);
    EXPECT_TRUE(wrong.empty()) << "a wall at (" << wrong.front().x() << ", " << wrong.front().y() << ")";
    // None of them is the robot's: it reported no map in manual mode.
    EXPECT_EQ(map.count(CellState::Wall), 0);
}
