# The os library's sources, listed once for this folder's library
# (CMakeLists.txt here) and the fuzz targets (tests/fuzz/project): a new file
# is added here and reaches both. program_folder.cpp is compiled with the
# build's RONNY_DATA_FROM_PROGRAM (RONNY_OS_PROGRAM_FOLDER_SOURCE).
set(RONNY_OS_SOURCES
    ${CMAKE_CURRENT_LIST_DIR}/pseudo_terminal.hpp
    ${CMAKE_CURRENT_LIST_DIR}/pseudo_terminal.cpp
    ${CMAKE_CURRENT_LIST_DIR}/program_folder.hpp
    ${CMAKE_CURRENT_LIST_DIR}/program_folder.cpp)
set(RONNY_OS_PROGRAM_FOLDER_SOURCE ${CMAKE_CURRENT_LIST_DIR}/program_folder.cpp)
