# `ronny`: the command-line tool (protocol, simulator, recordings). One file
# per subcommand (cmd_*.cpp), listed in subcommand_list.cpp.
include(${CMAKE_CURRENT_SOURCE_DIR}/sources.cmake)
add_executable(ronny ${RONNY_CLI_SOURCES})
# Qt6::Gui: `ronny report --png/--pdf` draws the report page (a
# QGuiApplication on the offscreen platform: no display needed).
target_link_libraries(ronny PRIVATE ronny::protocol_cpp ronny::recording ronny::mission ronny::pose ronny::sim ronny::os
                                    ronny::report_page ronny::version ronny::bringup Qt6::Gui)
ronny_warnings(ronny)
ronny_program(ronny)
