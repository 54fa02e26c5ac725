# `ronny`: the command-line tool (protocol, simulator, recordings). One file
# per subcommand (cmd_*.cpp), listed in subcommand_list.cpp.
add_executable(ronny
    main.cpp
    subcommand_list.cpp
    input.cpp
    output.cpp
    stream_args.cpp
    cmd_decode.cpp
    cmd_encode.cpp
    json_line.cpp
    recording_input.cpp
    help_argument.cpp
    cmd_export.cpp
    cmd_report.cpp
    csv_rows.cpp
    track_rows.cpp
    cmd_replay.cpp
    cmd_maze.cpp
    cmd_sim.cpp
    cmd_mission.cpp
    robot_argument.cpp
    emulator_program.cpp
    cmd_emu.cpp
    robot_port.cpp
    cmd_calibration.cpp)
# Qt6::Gui: `ronny report --png/--pdf` draws the report page (a
# QGuiApplication on the offscreen platform: no display needed).
target_link_libraries(ronny PRIVATE ronny::protocol_cpp ronny::recording ronny::mission ronny::pose ronny::sim ronny::os
                                    ronny::report_page ronny::version ronny::bringup Qt6::Gui)
ronny_warnings(ronny)
ronny_program(ronny)
