// Where the running program and its bundled data are. The install puts the
// programs in bin/ and the data (mazes, recordings, samples) in share/ronny;
// the build stages the same layout in the build tree (cmake/RonnyLayout.cmake),
// so a program finds its data by one path relative to its own folder,
// installed or not, and no path of the build machine is compiled in.
#ifndef RONNY_OS_PROGRAM_FOLDER_HPP
#define RONNY_OS_PROGRAM_FOLDER_HPP

#include <string>

namespace ronny::os {

// The folder of the running program's executable ("/usr/bin"); empty when
// the system does not say.
std::string programFolder();

// The bundled data folder of a program in `programFolder`
// ("/usr/bin" -> "/usr/share/ronny").
std::string dataFolder(const std::string &programFolder);
// The bundled data folder of the running program.
std::string dataFolder();

} // namespace ronny::os

#endif
