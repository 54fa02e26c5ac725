#include "sim/robot_profile_argument.hpp"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <system_error>

#include "sim/robot_profile_file.hpp"

namespace ronny::sim {

namespace {
constexpr const char *kProfileExtension = ".txt";

bool endsWith(const std::string &text, const std::string &tail)
{
    return text.size() >= tail.size() && text.compare(text.size() - tail.size(), tail.size(), tail) == 0;
}
} // namespace

std::string robotProfilePath(const std::string &argument, const std::string &bundledFolder)
{
    std::error_code error;
    const bool looksLikePath = argument.find('/') != std::string::npos || endsWith(argument, kProfileExtension);
    if (looksLikePath || std::filesystem::exists(argument, error) || bundledFolder.empty())
        return argument;
    return (std::filesystem::path(bundledFolder) / (argument + kProfileExtension)).string();
}

std::vector<std::string> bundledRobotProfiles(const std::string &bundledFolder)
{
    std::vector<std::string> names;
    std::error_code error;
    for (std::filesystem::directory_iterator it(bundledFolder, error), end; !error && it != end; it.increment(error)) {
        if (it->path().extension() == kProfileExtension)
            names.push_back(it->path().stem().string());
    }
    std::sort(names.begin(), names.end());
    return names;
}

std::optional<RobotProfile> loadRobotProfileArgument(const std::string &argument, const std::string &bundledFolder,
                                                     const std::string &prefix)
{
    const std::string path = robotProfilePath(argument, bundledFolder);
    const ProfileReadResult read = readRobotProfileFile(path);
    if (read.profile)
        return read.profile;
    for (const ProfileProblem &problem : read.problems)
        std::fprintf(stderr, "%s%s\n", prefix.c_str(), describe(problem, path).c_str());
    if (path != argument) {
        std::string names;
        for (const std::string &name : bundledRobotProfiles(bundledFolder))
            names += (names.empty() ? "" : ", ") + name;
        std::fprintf(stderr, "%s\"%s\" is no file; the bundled profiles: %s\n", prefix.c_str(), argument.c_str(),
                     names.empty() ? "none installed" : names.c_str());
    }
    return std::nullopt;
}

} // namespace ronny::sim
