#include "maze_file.hpp"

#include <fstream>
#include <sstream>

namespace ronny::sim {

std::string describe(const MazeProblem &problem, const std::string &fileName)
{
    std::ostringstream text;
    text << fileName << ':';
    if (problem.line > 0) {
        text << problem.line << ':';
        if (problem.column > 0)
            text << problem.column << ':';
    }
    text << ' ' << problem.message;
    return text.str();
}

namespace {

struct TextLine {
    int number;
    std::string text;
};

// Splits into lines, dropping a trailing '\r' (files edited on Windows).
std::vector<TextLine> splitLines(const std::string &text)
{
    std::vector<TextLine> lines;
    std::istringstream stream(text);
    std::string line;
    int number = 0;
    while (std::getline(stream, line)) {
        ++number;
        if (!line.empty() && line.back() == '\r')
            line.pop_back();
        lines.push_back({number, line});
    }
    return lines;
}

bool isMazeCharacter(char c)
{
    return c == static_cast<char>(Cell::Blocked) || c == static_cast<char>(Cell::Open) ||
           c == static_cast<char>(Cell::Goal) || c == static_cast<char>(Cell::Start);
}

// Maze lines: everything but comments; empty lines are allowed only at the end.
std::vector<TextLine> mazeLines(const std::vector<TextLine> &lines,
                                std::vector<MazeProblem> &problems)
{
    std::vector<TextLine> rows;
    size_t end = lines.size();
    while (end > 0 && lines[end - 1].text.empty())
        --end;
    for (size_t i = 0; i < end; ++i) {
        const TextLine &line = lines[i];
        if (!line.text.empty() && line.text[0] == ';')
            continue;
        if (line.text.empty()) {
            problems.push_back({line.number, 0, "empty line inside the maze"});
            continue;
        }
        rows.push_back(line);
    }
    return rows;
}

} // namespace

MazeReadResult parseMaze(const std::string &text)
{
    MazeReadResult result;
    const std::vector<TextLine> rows = mazeLines(splitLines(text), result.problems);
    if (rows.empty()) {
        result.problems.push_back({0, 0, "no maze lines (only comments or nothing)"});
        return result;
    }
    const size_t width = rows.front().text.size();
    for (const TextLine &row : rows) {
        if (row.text.size() != width)
            result.problems.push_back(
                {row.number, 0,
                 "line is " + std::to_string(row.text.size()) + " characters long, the first maze line " +
                     std::to_string(width)});
        for (size_t col = 0; col < row.text.size(); ++col)
            if (!isMazeCharacter(row.text[col]))
                result.problems.push_back({row.number, static_cast<int>(col) + 1,
                                           std::string("unknown character '") + row.text[col] +
                                               "' (use # . G S)"});
    }
    if (!result.problems.empty())
        return result;

    Maze maze(static_cast<int>(rows.size()), static_cast<int>(width));
    std::vector<int> sourceLines;
    for (size_t r = 0; r < rows.size(); ++r) {
        sourceLines.push_back(rows[r].number);
        for (size_t c = 0; c < width; ++c)
            maze.set({static_cast<int>(r), static_cast<int>(c)}, static_cast<Cell>(rows[r].text[c]));
    }
    maze.setSourceLines(std::move(sourceLines));
    result.maze = std::move(maze);
    return result;
}

MazeReadResult readMazeFile(const std::string &path)
{
    std::ifstream file(path, std::ios::binary);
    if (!file) {
        MazeReadResult result;
        result.problems.push_back({0, 0, "cannot open the file"});
        return result;
    }
    std::ostringstream contents;
    contents << file.rdbuf();
    return parseMaze(contents.str());
}

std::string formatMaze(const Maze &maze, const std::vector<std::string> &comments)
{
    std::string text;
    for (const std::string &comment : comments)
        text += "; " + comment + '\n';
    for (int row = 0; row < maze.rows(); ++row) {
        for (int col = 0; col < maze.cols(); ++col)
            text += static_cast<char>(maze.at({row, col}));
        text += '\n';
    }
    return text;
}

bool writeMazeFile(const std::string &path, const Maze &maze,
                   const std::vector<std::string> &comments, std::string *error)
{
    std::ofstream file(path, std::ios::binary | std::ios::trunc);
    if (file)
        file << formatMaze(maze, comments);
    if (!file) {
        if (error)
            *error = "cannot write " + path;
        return false;
    }
    return true;
}

} // namespace ronny::sim
