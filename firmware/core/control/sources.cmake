# The control core's sources, shared by the host library (CMakeLists.txt here)
# and the AVR image (firmware/avr/control): the very same files on both.
set(RONNY_FW_CONTROL_SOURCES
    ${CMAKE_CURRENT_LIST_DIR}/control_compass.c
    ${CMAKE_CURRENT_LIST_DIR}/control_map.c
    ${CMAKE_CURRENT_LIST_DIR}/control_map_resend.c
    ${CMAKE_CURRENT_LIST_DIR}/control_route.c
    ${CMAKE_CURRENT_LIST_DIR}/control_flood_fill.c
    ${CMAKE_CURRENT_LIST_DIR}/control_regulator.c
    ${CMAKE_CURRENT_LIST_DIR}/control_balance.c
    ${CMAKE_CURRENT_LIST_DIR}/control_drive.c
    ${CMAKE_CURRENT_LIST_DIR}/control_motion.c
    ${CMAKE_CURRENT_LIST_DIR}/control_manual.c
    ${CMAKE_CURRENT_LIST_DIR}/control_reports.c
    ${CMAKE_CURRENT_LIST_DIR}/control_mission.c
    ${CMAKE_CURRENT_LIST_DIR}/control_mission_steps.c
    ${CMAKE_CURRENT_LIST_DIR}/control_enter_maze.c
    ${CMAKE_CURRENT_LIST_DIR}/control_search.c
    ${CMAKE_CURRENT_LIST_DIR}/control_navigate.c
    ${CMAKE_CURRENT_LIST_DIR}/control_return.c
    ${CMAKE_CURRENT_LIST_DIR}/control_package.c
    ${CMAKE_CURRENT_LIST_DIR}/control_end.c
    ${CMAKE_CURRENT_LIST_DIR}/control_unit.c)
set(RONNY_FW_CONTROL_INCLUDE_DIR ${CMAKE_CURRENT_LIST_DIR})
