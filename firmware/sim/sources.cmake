# The simulator's sources, listed once for this folder's libraries
# (CMakeLists.txt here) and the fuzz targets (tests/fuzz/project), which
# compile the whole lists with clang: a new file is added to its library's
# list here and reaches both.
#
# ronny_sim_maze: maze model, files, checks, generation.
set(RONNY_SIM_MAZE_SOURCES
    ${CMAKE_CURRENT_LIST_DIR}/maze.cpp
    ${CMAKE_CURRENT_LIST_DIR}/bounded_text_file.cpp
    ${CMAKE_CURRENT_LIST_DIR}/maze_file.cpp
    ${CMAKE_CURRENT_LIST_DIR}/maze_check.cpp
    ${CMAKE_CURRENT_LIST_DIR}/maze_generate.cpp
    ${CMAKE_CURRENT_LIST_DIR}/maze_paths.cpp
    ${CMAKE_CURRENT_LIST_DIR}/maze_load.cpp
    ${CMAKE_CURRENT_LIST_DIR}/maze_argument.cpp
    ${CMAKE_CURRENT_LIST_DIR}/random.cpp)
# ronny_sim_world: the physical world of one robot profile, and the judge.
set(RONNY_SIM_WORLD_SOURCES
    ${CMAKE_CURRENT_LIST_DIR}/plane.cpp
    ${CMAKE_CURRENT_LIST_DIR}/robot_profile.cpp
    ${CMAKE_CURRENT_LIST_DIR}/robot_profile_file.cpp
    ${CMAKE_CURRENT_LIST_DIR}/robot_profile_argument.cpp
    ${CMAKE_CURRENT_LIST_DIR}/drive_train.cpp
    ${CMAKE_CURRENT_LIST_DIR}/ir_adc_model.cpp
    ${CMAKE_CURRENT_LIST_DIR}/tape_layout.cpp
    ${CMAKE_CURRENT_LIST_DIR}/package.cpp
    ${CMAKE_CURRENT_LIST_DIR}/world.cpp
    ${CMAKE_CURRENT_LIST_DIR}/robot_frame.cpp
    ${CMAKE_CURRENT_LIST_DIR}/truth_trace.cpp
    ${CMAKE_CURRENT_LIST_DIR}/pc_stream_monitor.cpp
    ${CMAKE_CURRENT_LIST_DIR}/mission_report.cpp
    ${CMAKE_CURRENT_LIST_DIR}/mission_observer.cpp
    ${CMAKE_CURRENT_LIST_DIR}/mission_timeline.cpp)
# ronny_sim: the three firmware cores on a simulated bus and UART.
set(RONNY_SIM_SOURCES
    ${CMAKE_CURRENT_LIST_DIR}/i2c_bus.cpp
    ${CMAKE_CURRENT_LIST_DIR}/uart_link.cpp
    ${CMAKE_CURRENT_LIST_DIR}/mission_run.cpp
    ${CMAKE_CURRENT_LIST_DIR}/readings_2015.cpp
    ${CMAKE_CURRENT_LIST_DIR}/simulation.cpp)
