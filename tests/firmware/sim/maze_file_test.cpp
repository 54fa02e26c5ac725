#include <gtest/gtest.h>

#include "sim/maze_file.hpp"

using namespace ronny::sim;

TEST(MazeFile, ReadsSquaresAndSkipsComments)
{
    const auto result = parseMaze("; a comment\n#G#\n#.#\n; another\n#S#\n");
    ASSERT_TRUE(result.maze) << result.problems.size();
    const Maze &maze = *result.maze;
    EXPECT_EQ(maze.rows(), 3);
    EXPECT_EQ(maze.cols(), 3);
    EXPECT_EQ(maze.at({0, 1}), Cell::Goal);
    EXPECT_EQ(maze.at({1, 1}), Cell::Open);
    EXPECT_EQ(maze.at({2, 1}), Cell::Start);
    EXPECT_EQ(maze.at({2, 0}), Cell::Blocked);
    // Rows remember their file lines, comments counted.
    EXPECT_EQ(maze.sourceLine(0), 2);
    EXPECT_EQ(maze.sourceLine(2), 5);
}

TEST(MazeFile, OutsideTheGridIsBlocked)
{
    const auto result = parseMaze("S.G\n");
    ASSERT_TRUE(result.maze);
    EXPECT_EQ(result.maze->at({-1, 0}), Cell::Blocked);
    EXPECT_EQ(result.maze->at({0, 3}), Cell::Blocked);
    EXPECT_FALSE(result.maze->drivable({1, 1}));
}

TEST(MazeFile, AcceptsWindowsLineEndsAndTrailingEmptyLines)
{
    const auto result = parseMaze("#G#\r\n#S#\r\n\n\n");
    ASSERT_TRUE(result.maze);
    EXPECT_EQ(result.maze->rows(), 2);
}

TEST(MazeFile, ReportsLinesOfDifferentLength)
{
    const auto result = parseMaze("###\n; c\n##\n");
    EXPECT_FALSE(result.maze);
    ASSERT_EQ(result.problems.size(), 1u);
    EXPECT_EQ(result.problems[0].line, 3);
}

TEST(MazeFile, ReportsUnknownCharactersWithLineAndColumn)
{
    const auto result = parseMaze("#.#\n#x#\n");
    EXPECT_FALSE(result.maze);
    ASSERT_EQ(result.problems.size(), 1u);
    EXPECT_EQ(result.problems[0].line, 2);
    EXPECT_EQ(result.problems[0].column, 2);
    EXPECT_NE(result.problems[0].message.find("'x'"), std::string::npos);
}

TEST(MazeFile, ReportsAnEmptyLineInsideTheMaze)
{
    const auto result = parseMaze("#.#\n\n#S#\n");
    EXPECT_FALSE(result.maze);
    ASSERT_FALSE(result.problems.empty());
    EXPECT_EQ(result.problems[0].line, 2);
}

TEST(MazeFile, ReportsAFileWithoutMaze)
{
    EXPECT_FALSE(parseMaze("").maze);
    EXPECT_FALSE(parseMaze("; only a comment\n").maze);
    EXPECT_EQ(parseMaze("").problems.size(), 1u);
}

TEST(MazeFile, ReportsAMissingFile)
{
    const auto result = readMazeFile("/nonexistent/dir/no-such-maze.txt");
    EXPECT_FALSE(result.maze);
    ASSERT_EQ(result.problems.size(), 1u);
    EXPECT_EQ(describe(result.problems[0], "x.txt"), "x.txt: cannot open the file: No such file or directory");
}

TEST(MazeFile, FormatReadsBackTheSameMaze)
{
    const std::string text = "#G.#\n##.#\n##S#\n";
    const auto result = parseMaze(text);
    ASSERT_TRUE(result.maze);
    EXPECT_EQ(formatMaze(*result.maze), text);
    EXPECT_EQ(formatMaze(*result.maze, {"hello"}), "; hello\n" + text);
}

TEST(MazeFile, DescribesProblemsWithTheirLocation)
{
    EXPECT_EQ(describe({3, 7, "bad"}, "m.txt"), "m.txt:3:7: bad");
    EXPECT_EQ(describe({3, 0, "bad"}, "m.txt"), "m.txt:3: bad");
}

namespace ronny::sim {
namespace {

TEST(MazeFileEndings, CrOnlyCrLfAndLfLineEndingsGiveTheSameMaze)
{
    const auto lf = parseMaze("; comment\n#G.#\n##.#\n##S#\n");
    const auto cr = parseMaze("; comment\r#G.#\r##.#\r##S#\r");
    const auto crlf = parseMaze("; comment\r\n#G.#\r\n##.#\r\n##S#\r\n");
    ASSERT_TRUE(lf.maze && cr.maze && crlf.maze) << (cr.problems.empty() ? "" : cr.problems[0].message);
    EXPECT_EQ(formatMaze(*cr.maze), formatMaze(*lf.maze));
    EXPECT_EQ(formatMaze(*crlf.maze), formatMaze(*lf.maze));
    EXPECT_EQ(cr.maze->sourceLine(2), 4);
}

TEST(MazeFileEndings, AByteOrderMarkIsSkippedAndTheCommentStaysAComment)
{
    const auto marked = parseMaze("\xEF\xBB\xBF; made in an editor\n#G.#\n##.#\n##S#\n");
    ASSERT_TRUE(marked.maze) << marked.problems.front().message;
    EXPECT_EQ(marked.maze->rows(), 3);
    EXPECT_EQ(formatMaze(*marked.maze), "#G.#\n##.#\n##S#\n");
}

} // namespace
} // namespace ronny::sim
