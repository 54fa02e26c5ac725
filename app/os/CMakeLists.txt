# ronny::os: what the programs ask of the operating system and share: a
# pseudo-terminal that plays the robot's serial port, and where the running
# program and its bundled data are. No Qt: `ronny`, `ronny-emu` and the
# station all link it.
ronny_app_library(os
    pseudo_terminal.hpp pseudo_terminal.cpp
    program_folder.hpp program_folder.cpp)
# Where the data lies relative to the program (cmake/RonnyLayout.cmake).
set_source_files_properties(program_folder.cpp PROPERTIES COMPILE_DEFINITIONS
  "RONNY_DATA_FROM_PROGRAM=\"${RONNY_DATA_FROM_PROGRAM}\"")
