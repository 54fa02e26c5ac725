#include "cli/robot_argument.hpp"

#include "os/program_folder.hpp"
#include "sim/robot_profile_argument.hpp"

namespace ronny::cli {

std::optional<sim::RobotProfile> loadRobotArgument(const std::string &argument, const std::string &prefix)
{
    if (argument.empty())
        return sim::RobotProfile{};
    return sim::loadRobotProfileArgument(argument, os::dataFolder() + "/robots", prefix);
}

} // namespace ronny::cli
