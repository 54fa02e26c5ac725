# The station library's sources, listed once for this folder's library
# (CMakeLists.txt here) and the fuzz targets (tests/fuzz/project).
#
# ronny-station's command line, which needs QtCore alone: the fuzz targets
# compile this list, so a file it calls goes in it (or in a library's list).
set(RONNY_STATION_COMMAND_LINE_SOURCES
    ${CMAKE_CURRENT_LIST_DIR}/command_line.hpp
    ${CMAKE_CURRENT_LIST_DIR}/command_line.cpp
    ${CMAKE_CURRENT_LIST_DIR}/appearance_choice.hpp
    ${CMAKE_CURRENT_LIST_DIR}/appearance_choice.cpp)
# The whole library: the window, its settings, menus and command line.
set(RONNY_STATION_SOURCES ${RONNY_STATION_COMMAND_LINE_SOURCES}
    ${CMAKE_CURRENT_LIST_DIR}/station_settings.hpp
    ${CMAKE_CURRENT_LIST_DIR}/station_settings.cpp
    ${CMAKE_CURRENT_LIST_DIR}/appearance.hpp
    ${CMAKE_CURRENT_LIST_DIR}/appearance.cpp
    ${CMAKE_CURRENT_LIST_DIR}/dock_arrangement.hpp
    ${CMAKE_CURRENT_LIST_DIR}/dock_arrangement.cpp
    ${CMAKE_CURRENT_LIST_DIR}/main_window.hpp
    ${CMAKE_CURRENT_LIST_DIR}/main_window.cpp
    ${CMAKE_CURRENT_LIST_DIR}/mission_reports.hpp
    ${CMAKE_CURRENT_LIST_DIR}/mission_reports.cpp
    ${CMAKE_CURRENT_LIST_DIR}/open_failure_echo.hpp
    ${CMAKE_CURRENT_LIST_DIR}/open_failure_echo.cpp
    ${CMAKE_CURRENT_LIST_DIR}/port_memory.hpp
    ${CMAKE_CURRENT_LIST_DIR}/port_memory.cpp
    ${CMAKE_CURRENT_LIST_DIR}/bundled_maze.hpp
    ${CMAKE_CURRENT_LIST_DIR}/bundled_maze.cpp
    ${CMAKE_CURRENT_LIST_DIR}/gamepad_driving.hpp
    ${CMAKE_CURRENT_LIST_DIR}/gamepad_driving.cpp
    ${CMAKE_CURRENT_LIST_DIR}/gamepad_menu.hpp
    ${CMAKE_CURRENT_LIST_DIR}/gamepad_menu.cpp
    ${CMAKE_CURRENT_LIST_DIR}/station_language.hpp
    ${CMAKE_CURRENT_LIST_DIR}/station_language.cpp
    ${CMAKE_CURRENT_LIST_DIR}/language_menu.hpp
    ${CMAKE_CURRENT_LIST_DIR}/language_menu.cpp
    ${CMAKE_CURRENT_LIST_DIR}/calibration_exchange.hpp
    ${CMAKE_CURRENT_LIST_DIR}/calibration_exchange.cpp
    ${CMAKE_CURRENT_LIST_DIR}/bringup_picture.hpp
    ${CMAKE_CURRENT_LIST_DIR}/bringup_picture.cpp
    ${CMAKE_CURRENT_LIST_DIR}/bringup_drive.hpp
    ${CMAKE_CURRENT_LIST_DIR}/bringup_drive.cpp
    ${CMAKE_CURRENT_LIST_DIR}/bringup_step.hpp
    ${CMAKE_CURRENT_LIST_DIR}/bringup_step.cpp
    ${CMAKE_CURRENT_LIST_DIR}/bringup_sensor_steps.hpp
    ${CMAKE_CURRENT_LIST_DIR}/bringup_sensor_steps.cpp
    ${CMAKE_CURRENT_LIST_DIR}/bringup_motion_steps.hpp
    ${CMAKE_CURRENT_LIST_DIR}/bringup_motion_steps.cpp
    ${CMAKE_CURRENT_LIST_DIR}/bringup_switch_step.hpp
    ${CMAKE_CURRENT_LIST_DIR}/bringup_switch_step.cpp
    ${CMAKE_CURRENT_LIST_DIR}/bringup_write_page.hpp
    ${CMAKE_CURRENT_LIST_DIR}/bringup_write_page.cpp
    ${CMAKE_CURRENT_LIST_DIR}/bringup_dialog.hpp
    ${CMAKE_CURRENT_LIST_DIR}/bringup_dialog.cpp)
