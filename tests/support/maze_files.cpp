#include "tests/support/maze_files.hpp"

#include <algorithm>
#include <system_error>

namespace ronny::test {

std::vector<std::filesystem::path> mazeFilesIn(const std::filesystem::path &folder)
{
    std::vector<std::filesystem::path> files;
    std::error_code error;
    for (std::filesystem::directory_iterator entry(folder, error), end; !error && entry != end; entry.increment(error))
        if (entry->path().extension() == ".txt")
            files.push_back(entry->path());
    std::sort(files.begin(), files.end());
    return files;
}

} // namespace ronny::test
