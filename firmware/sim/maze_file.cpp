#include "sim/maze_file.hpp"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <optional>
#include <sstream>

#include "sim/bounded_text_file.hpp"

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

// Splits into lines ended by "\n", "\r\n" or a lone "\r" (files edited on
// Windows or old Macs), after a UTF-8 byte order mark some editors write.
std::vector<TextLine> splitLines(const std::string &text)
{
    static const std::string byteOrderMark = "\xEF\xBB\xBF";
    std::vector<TextLine> lines;
    std::size_t at = text.compare(0, byteOrderMark.size(), byteOrderMark) == 0 ? byteOrderMark.size() : 0;
    int number = 0;
    while (at < text.size()) {
        const std::size_t end = text.find_first_of("\r\n", at);
        lines.push_back({++number, text.substr(at, end == std::string::npos ? std::string::npos : end - at)});
        if (end == std::string::npos)
            break;
        at = end + (text.compare(end, 2, "\r\n") == 0 ? 2 : 1);
    }
    return lines;
}

// A character for a message: itself when printable, else its code, so that a
// NUL or a control byte never cuts or garbles the message.
std::string shown(char c)
{
    if (c >= 0x20 && c < 0x7f)
        return std::string("'") + c + "'";
    char code[8];
    std::snprintf(code, sizeof code, "0x%02x", static_cast<unsigned char>(c));
    return code;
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

// A text that is mostly no maze squares (a letter, a program, a binary
// file) is one problem, "not a maze", not one per character.
std::optional<MazeProblem> notAMazeProblem(const std::vector<TextLine> &rows)
{
    size_t characters = 0;
    size_t foreign = 0;
    MazeProblem first;
    char firstForeign = 0;
    for (const TextLine &row : rows) {
        for (size_t col = 0; col < row.text.size(); ++col) {
            ++characters;
            if (isMazeCharacter(row.text[col]) || foreign++ > 0)
                continue;
            first = {row.number, static_cast<int>(col) + 1, ""};
            firstForeign = row.text[col];
        }
    }
    if (foreign * 2 <= characters)
        return std::nullopt;
    first.message = "not a maze file: " + std::to_string(foreign) + " of its " + std::to_string(characters) +
                    " characters are no square (a maze has only # . G S; the first here is " + shown(firstForeign) + ")";
    return first;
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
    if (const std::optional<MazeProblem> notAMaze = notAMazeProblem(rows)) {
        result.problems.push_back(*notAMaze);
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
                                           "unknown character " + shown(row.text[col]) + " (use # . G S)"});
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

namespace {

MazeReadResult refusal(const std::string &why)
{
    MazeReadResult result;
    result.problems.push_back({0, 0, why});
    return result;
}

} // namespace

MazeReadResult readMazeFile(const std::string &path)
{
    std::string why;
    const auto text = readBoundedTextFile(path, kMaxMazeFileBytes, "a maze", &why);
    return text ? parseMaze(*text) : refusal(why);
}

std::vector<std::string> describeProblems(const std::vector<MazeProblem> &problems,
                                          const std::string &fileName)
{
    std::vector<std::string> lines;
    for (std::size_t i = 0; i < problems.size() && i < kMaxProblemsShown; ++i)
        lines.push_back(describe(problems[i], fileName));
    if (problems.size() > kMaxProblemsShown)
        lines.push_back(fileName + ": " + std::to_string(problems.size() - kMaxProblemsShown) +
                        " more problems not shown");
    return lines;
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
            *error = "cannot write " + path + ": " + std::strerror(errno);
        return false;
    }
    return true;
}

} // namespace ronny::sim
