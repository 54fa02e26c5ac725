#include "os/program_folder.hpp"

#include <climits>
#include <filesystem>

#include <unistd.h>

namespace ronny::os {

std::string programFolder()
{
    char self[PATH_MAX];
    const ssize_t length = ::readlink("/proc/self/exe", self, sizeof self - 1);
    if (length <= 0)
        return {};
    const std::string path(self, static_cast<size_t>(length));
    return path.substr(0, path.find_last_of('/'));
}

std::string dataFolder(const std::string &programFolder)
{
    // RONNY_DATA_FROM_PROGRAM: "../share/ronny", from cmake/RonnyLayout.cmake.
    return (std::filesystem::path(programFolder) / RONNY_DATA_FROM_PROGRAM).lexically_normal().string();
}

std::string dataFolder() { return dataFolder(programFolder()); }

} // namespace ronny::os
