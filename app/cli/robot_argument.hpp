// `--robot PROFILE` of the `ronny` commands that run a robot: the profile
// of a file or of a bundled name (robots/ in the bundled data folder), the
// nominal robot when the option was not given.
#ifndef RONNY_CLI_ROBOT_ARGUMENT_HPP
#define RONNY_CLI_ROBOT_ARGUMENT_HPP

#include <optional>
#include <string>

#include "sim/robot_profile.hpp"

namespace ronny::cli {

// Nothing after printing the problems after `prefix` ("ronny sim: ").
std::optional<sim::RobotProfile> loadRobotArgument(const std::string &argument, const std::string &prefix);

} // namespace ronny::cli

#endif
