# `ronny`: the command-line tool (protocol, simulator, recordings).
configure_file(${PROJECT_SOURCE_DIR}/cmake/ronny_version.h.in
               ${CMAKE_CURRENT_BINARY_DIR}/generated/ronny_version.h @ONLY)

add_executable(ronny
    main.cpp
    commands.cpp
    input.cpp
    stream_args.cpp
    cmd_decode.cpp
    cmd_encode.cpp
    recording_input.cpp
    pseudo_terminal.cpp
    maze_argument.cpp
    cmd_export.cpp
    cmd_replay.cpp
    cmd_maze.cpp
    cmd_sim.cpp
    cmd_mission.cpp
    emulator_program.cpp
    cmd_emu.cpp)
target_include_directories(ronny PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}
                                         ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_link_libraries(ronny PRIVATE ronny_protocol_cpp ronny_recording ronny_sim)
ronny_warnings(ronny)
install(TARGETS ronny RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
