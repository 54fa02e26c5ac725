# The control core's sources, shared by the host library (CMakeLists.txt here)
# and the AVR image (firmware/avr/control): the very same files on both.
# The mission's files are in mission/, part of this library. Headers are
# included by their path from firmware/: "core/control/mission/mission.h".
set(RONNY_FW_CONTROL_SOURCES
    ${CMAKE_CURRENT_LIST_DIR}/control_calibration.c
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
    ${CMAKE_CURRENT_LIST_DIR}/control_phase.c
    ${CMAKE_CURRENT_LIST_DIR}/control_stall.c
    ${CMAKE_CURRENT_LIST_DIR}/control_debounce.c
    ${CMAKE_CURRENT_LIST_DIR}/control_readings.c
    ${CMAKE_CURRENT_LIST_DIR}/control_start_watch.c
    ${CMAKE_CURRENT_LIST_DIR}/mission/mission.c
    ${CMAKE_CURRENT_LIST_DIR}/mission/mission_steps.c
    ${CMAKE_CURRENT_LIST_DIR}/mission/stand_still_state.c
    ${CMAKE_CURRENT_LIST_DIR}/mission/enter_maze_state.c
    ${CMAKE_CURRENT_LIST_DIR}/mission/search_state.c
    ${CMAKE_CURRENT_LIST_DIR}/mission/navigate_state.c
    ${CMAKE_CURRENT_LIST_DIR}/mission/return_state.c
    ${CMAKE_CURRENT_LIST_DIR}/mission/grab_package_state.c
    ${CMAKE_CURRENT_LIST_DIR}/mission/drop_package_state.c
    ${CMAKE_CURRENT_LIST_DIR}/mission/end_state.c
    ${CMAKE_CURRENT_LIST_DIR}/control_unit.c)
