// Where the pose tests write their files: their folder of the build tree.
#ifndef RONNY_TESTS_POSE_OUTPUT_FILE_HPP
#define RONNY_TESTS_POSE_OUTPUT_FILE_HPP

#include <string>

namespace ronny::pose::test {

inline std::string testFile(const std::string &name) { return std::string(RONNY_TEST_OUTPUT_DIR) + "/" + name; }

} // namespace ronny::pose::test

#endif
