// The robot profile named on a command line (`--robot PROFILE` of `ronny
// sim|mission|emu`, `ronny-emu` and `ronny-station`): a file path, or the
// name of a bundled profile ("nominal", "2015-measured": resources/robots,
// installed in the bundled data folder's robots/).
#ifndef RONNY_SIM_ROBOT_PROFILE_ARGUMENT_HPP
#define RONNY_SIM_ROBOT_PROFILE_ARGUMENT_HPP

#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "sim/robot_profile.hpp"

namespace ronny::sim {

// The file `argument` names: itself when it is an existing file or looks
// like a path (has a '/' or ends in ".txt"), else `bundledFolder`/NAME.txt.
std::string robotProfilePath(const std::string &argument, const std::string &bundledFolder);

// The bundled profiles' names (sorted), for messages and help.
std::vector<std::string> bundledRobotProfiles(const std::string &bundledFolder);

// The profile, or its problems, one line each ("FILE:LINE: problem"; for a
// name that is no file, the bundled profiles' names too).
std::variant<RobotProfile, std::vector<std::string>> readRobotProfileArgument(const std::string &argument,
                                                                              const std::string &bundledFolder);

// The profile, or nothing after printing its problems to stderr, one line
// each after `prefix` (a program's "ronny sim: ").
std::optional<RobotProfile> loadRobotProfileArgument(const std::string &argument, const std::string &bundledFolder,
                                                     const std::string &prefix = {});

} // namespace ronny::sim

#endif
