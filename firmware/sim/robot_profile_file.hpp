// Robot profile files (docs/robot-profiles.md): plain text, one fact per
// line as "key value..." ("degrees_per_rotation_unit 0.857"), lines
// starting with ';' are comments, so is the rest of a line after ';'. A key
// left out keeps the nominal robot's value; an unknown key, a key given
// twice, a value that is no number or outside its plausible span is a
// problem with its line number.
#ifndef RONNY_SIM_ROBOT_PROFILE_FILE_HPP
#define RONNY_SIM_ROBOT_PROFILE_FILE_HPP

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "sim/robot_profile.hpp"

namespace ronny::sim {

struct ProfileProblem {
    int line = 0; // 1-based, comments included; 0 for the whole file
    std::string message;
};

struct ProfileReadResult {
    std::optional<RobotProfile> profile; // only when there is no problem
    std::vector<ProfileProblem> problems;
};

// A profile is a few hundred bytes; anything much larger is a wrong file.
constexpr std::size_t kMaxProfileFileBytes = 16 * 1024;

ProfileReadResult parseRobotProfile(const std::string &text);
// Refuses directories, unreadable files and files above the limit with one
// problem that says why.
ProfileReadResult readRobotProfileFile(const std::string &path);

// "FILE:3: ..." ("FILE: ..." without a line).
std::string describe(const ProfileProblem &problem, const std::string &fileName);

} // namespace ronny::sim

#endif
