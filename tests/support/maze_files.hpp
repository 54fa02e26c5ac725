// The maze files of a folder (resources/mazes: the bundled ones), in name
// order: what the tests and benchmarks that run "every bundled maze" walk.
#ifndef RONNY_TESTS_SUPPORT_MAZE_FILES_HPP
#define RONNY_TESTS_SUPPORT_MAZE_FILES_HPP

#include <filesystem>
#include <vector>

namespace ronny::test {

// Every *.txt file directly in `folder`, sorted by name; empty when the
// folder cannot be read.
std::vector<std::filesystem::path> mazeFilesIn(const std::filesystem::path &folder);

} // namespace ronny::test

#endif
