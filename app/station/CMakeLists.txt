# ronny-station: the Qt 6 ground station. ronny::station is the window
# that joins links, models and widgets, its command line and settings;
# tests and benchmarks link exactly the code the program runs.
set(CMAKE_AUTOMOC ON)
ronny_app_library(station
    station_settings.hpp station_settings.cpp
    appearance.hpp appearance.cpp
    dock_arrangement.hpp dock_arrangement.cpp
    main_window.hpp main_window.cpp
    mission_reports.hpp mission_reports.cpp
    command_line.hpp command_line.cpp
    open_failure_echo.hpp open_failure_echo.cpp
    port_memory.hpp port_memory.cpp
    bundled_maze.hpp bundled_maze.cpp
    gamepad_driving.hpp gamepad_driving.cpp
    gamepad_menu.hpp gamepad_menu.cpp)
# The maze a new user sees first (resources/mazes, bundled with the
# programs; its folder: ronny::os).
set_source_files_properties(bundled_maze.cpp PROPERTIES COMPILE_DEFINITIONS
  "RONNY_DEFAULT_MAZE_NAME=\"09-goal-far.txt\"")
target_link_libraries(ronny_station PUBLIC ronny::widgets ronny::session ronny::link ronny::model ronny::version
                                           ronny::gamepad ronny::teleop Qt6::Widgets
                                    PRIVATE ronny::os)

add_executable(ronny-station main.cpp)
target_link_libraries(ronny-station PRIVATE ronny::station)
ronny_warnings(ronny-station)
ronny_program(ronny-station)
