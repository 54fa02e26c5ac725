# The sources of `ronny`, listed once for this folder's program
# (CMakeLists.txt here) and the fuzz targets (tests/fuzz/project).
#
# The text forms of the tool's streams: the JSON lines `ronny encode` reads
# and the CSV rows `ronny export --csv` writes. They need the protocol and
# recording libraries alone; the fuzz targets compile this list, so a file
# these call goes in it (or in a library's list).
set(RONNY_CLI_TEXT_FORM_SOURCES
    ${CMAKE_CURRENT_LIST_DIR}/json_line.cpp
    ${CMAKE_CURRENT_LIST_DIR}/csv_rows.cpp)
# The whole program: one file per subcommand (cmd_*.cpp), listed in subcommand_list.cpp.
set(RONNY_CLI_SOURCES ${RONNY_CLI_TEXT_FORM_SOURCES}
    ${CMAKE_CURRENT_LIST_DIR}/main.cpp
    ${CMAKE_CURRENT_LIST_DIR}/subcommand_list.cpp
    ${CMAKE_CURRENT_LIST_DIR}/input.cpp
    ${CMAKE_CURRENT_LIST_DIR}/output.cpp
    ${CMAKE_CURRENT_LIST_DIR}/stream_args.cpp
    ${CMAKE_CURRENT_LIST_DIR}/cmd_decode.cpp
    ${CMAKE_CURRENT_LIST_DIR}/cmd_encode.cpp
    ${CMAKE_CURRENT_LIST_DIR}/recording_input.cpp
    ${CMAKE_CURRENT_LIST_DIR}/help_argument.cpp
    ${CMAKE_CURRENT_LIST_DIR}/cmd_export.cpp
    ${CMAKE_CURRENT_LIST_DIR}/cmd_report.cpp
    ${CMAKE_CURRENT_LIST_DIR}/track_rows.cpp
    ${CMAKE_CURRENT_LIST_DIR}/cmd_replay.cpp
    ${CMAKE_CURRENT_LIST_DIR}/cmd_maze.cpp
    ${CMAKE_CURRENT_LIST_DIR}/cmd_sim.cpp
    ${CMAKE_CURRENT_LIST_DIR}/cmd_mission.cpp
    ${CMAKE_CURRENT_LIST_DIR}/robot_argument.cpp
    ${CMAKE_CURRENT_LIST_DIR}/emulator_program.cpp
    ${CMAKE_CURRENT_LIST_DIR}/cmd_emu.cpp
    ${CMAKE_CURRENT_LIST_DIR}/robot_port.cpp
    ${CMAKE_CURRENT_LIST_DIR}/cmd_calibration.cpp)
