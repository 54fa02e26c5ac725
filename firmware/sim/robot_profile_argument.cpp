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

std::variant<RobotProfile, std::vector<std::string>> readRobotProfileArgument(const std::string &argument,
                                                                              const std::string &bundledFolder)
{
    const std::string path = robotProfilePath(argument, bundledFolder);
    const ProfileReadResult read = readRobotProfileFile(path);
    if (read.profile)
        return *read.profile;
    std::vector<std::string> lines;
    for (const ProfileProblem &problem : read.problems)
        lines.push_back(describe(problem, path));
    if (path != argument) {
        std::string names;
        for (const std::string &name : bundledRobotProfiles(bundledFolder))
            names += (names.empty() ? "" : ", ") + name;
        lines.push_back("\"" + argument + "\" is no file; the bundled profiles: " +
                        (names.empty() ? std::string("none installed") : names));
    }
    return lines;
}

std::optional<RobotProfile> loadRobotProfileArgument(const std::string &argument, const std::string &bundledFolder,
                                                     const std::string &prefix)
{
    auto read = readRobotProfileArgument(argument, bundledFolder);
    if (auto *profile = std::get_if<RobotProfile>(&read))
        return *profile;
    for (const std::string &line : std::get<std::vector<std::string>>(read))
        std::fprintf(stderr, "%s%s\n", prefix.c_str(), line.c_str());
    return std::nullopt;
}

} // namespace ronny::sim
