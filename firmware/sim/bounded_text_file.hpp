// Reading a small text file that a person names (a maze, a robot profile)
// without trusting it: a directory, an unreadable file or one larger than
// the limit (a device, a wrong file) is refused with the reason, and never
// more than limit + 1 bytes are read.
#ifndef RONNY_SIM_BOUNDED_TEXT_FILE_HPP
#define RONNY_SIM_BOUNDED_TEXT_FILE_HPP

#include <cstddef>
#include <optional>
#include <string>

namespace ronny::sim {

// The whole text, or nothing with *why set ("cannot open the file: No such
// file or directory", "the file is larger than 16384 bytes, the limit for a
// maze": `what` names the kind of file).
std::optional<std::string> readBoundedTextFile(const std::string &path, std::size_t limit, const std::string &what,
                                               std::string *why);

} // namespace ronny::sim

#endif
