#include <gtest/gtest.h>

#include <string>

#include "sim/maze_check.hpp"
#include "sim/maze_file.hpp"

using namespace ronny::sim;

namespace {

std::vector<MazeProblem> check(const std::string &text)
{
    const auto result = parseMaze(text);
    EXPECT_TRUE(result.maze) << "test maze does not parse";
    return result.maze ? checkMaze(*result.maze) : std::vector<MazeProblem>{};
}

bool mentions(const std::vector<MazeProblem> &problems, const std::string &words, int line, int column)
{
    for (const MazeProblem &p : problems)
        if (p.message.find(words) != std::string::npos && p.line == line && p.column == column)
            return true;
    return false;
}

} // namespace

TEST(MazeCheck, AcceptsAValidMaze)
{
    EXPECT_TRUE(check("#####\n#G..#\n###.#\n#...#\n#.###\n#S###\n").empty());
}

TEST(MazeCheck, RequiresExactlyOneStartAndGoal)
{
    const auto none = check("#.#\n#.#\n");
    EXPECT_TRUE(mentions(none, "no start area", 0, 0));
    EXPECT_TRUE(mentions(none, "no goal", 0, 0));

    const auto two = check("S.G.S\n#####\n#####\n");
    EXPECT_TRUE(mentions(two, "second start area", 1, 5));
}

TEST(MazeCheck, TheStartAreaLiesOnTheEdgeNextToOneDrivableSquare)
{
    const auto inside = check("#####\n#.S.#\n#G###\n");
    EXPECT_TRUE(mentions(inside, "edge of the grid", 2, 3));
    EXPECT_TRUE(mentions(inside, "touches 2", 2, 3));

    const auto alone = check("#G#\n#.#\n###\n#S#\n");
    EXPECT_TRUE(mentions(alone, "touches 0", 4, 2));
}

TEST(MazeCheck, DrivableSquaresFitInFifteenByFifteen)
{
    std::string text = "; sixteen wide\n";
    text += "G...............\n";
    text += "###############.\n";
    text += "###############S\n";
    const auto problems = check(text);
    EXPECT_TRUE(mentions(problems, "16 x 2", 2, 1));

    std::string fits = "G..............\n##############.\n##############S\n";
    EXPECT_TRUE(check(fits).empty());
}

TEST(MazeCheck, EveryDrivableSquareIsReachable)
{
    const auto problems = check("#G#.\n#.##\n#S##\n");
    ASSERT_EQ(problems.size(), 1u);
    EXPECT_TRUE(mentions(problems, "not reachable", 1, 4));
}

TEST(MazeCheck, CorridorsAreOneSquareWide)
{
    const auto problems = check("#G..#\n#..##\n#.###\n#S###\n");
    EXPECT_TRUE(mentions(problems, "2 x 2", 1, 2));
}
