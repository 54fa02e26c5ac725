# ronny::os: what the programs ask of the operating system and share: a
# pseudo-terminal that plays the robot's serial port, and where the running
# program and its bundled data are. No Qt: `ronny`, `ronny-emu` and the
# station all link it.
include(${CMAKE_CURRENT_SOURCE_DIR}/sources.cmake)
ronny_app_library(os ${RONNY_OS_SOURCES})
# Where the data lies relative to the program (cmake/RonnyLayout.cmake).
set_source_files_properties(${RONNY_OS_PROGRAM_FOLDER_SOURCE} PROPERTIES COMPILE_DEFINITIONS
  "RONNY_DATA_FROM_PROGRAM=\"${RONNY_DATA_FROM_PROGRAM}\"")
