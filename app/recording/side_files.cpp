#include "recording/side_files.hpp"

#include <algorithm>
#include <filesystem>
#include <system_error>

namespace ronny::recording {

std::string sideFilePath(const std::string &recordingPath, const std::string &kind)
{
    return recordingPath + "." + kind;
}

std::vector<std::string> sideFilesOf(const std::string &recordingPath)
{
    namespace fs = std::filesystem;
    const fs::path recording(recordingPath);
    const std::string prefix = recording.filename().string() + ".";
    fs::path folder = recording.parent_path();
    if (folder.empty()) {
        folder = ".";
    }
    std::vector<std::string> found;
    std::error_code error;
    for (fs::directory_iterator it(folder, error), end; !error && it != end; it.increment(error)) {
        const std::string name = it->path().filename().string();
        if (name.size() > prefix.size() && name.compare(0, prefix.size(), prefix) == 0 &&
            it->is_regular_file(error)) {
            found.push_back((recording.parent_path() / name).string());
        }
    }
    std::sort(found.begin(), found.end());
    return found;
}

} // namespace ronny::recording
