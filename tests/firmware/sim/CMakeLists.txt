# Tests of the simulator (firmware/sim): mazes, world, simulation, missions.
set(RONNY_MAZE_DIR ${PROJECT_SOURCE_DIR}/resources/mazes)
find_package(nlohmann_json 3.10 REQUIRED)

# One executable, sim_tests (ctest names "firmware.sim."): the maze model, the world
# and its parts, the simulation, whole missions (slow in the sanitizer build:
# a few minutes, so each mission suite is its own ctest test that ctest -j
# runs side by side). The `ronny` tool's simulator commands are tested in
# tests/cli, with the other commands.
add_executable(sim_tests
    maze_file_test.cpp
    maze_check_test.cpp
    maze_generate_test.cpp
    bundled_mazes_test.cpp
    drive_train_test.cpp
    world_test.cpp
    robot_frame_test.cpp
    i2c_bus_test.cpp
    uart_link_test.cpp
    simulation_test.cpp
    reports_test.cpp
    mission_test.cpp
    mission_stream_test.cpp
    readings_2015_test.cpp
    robot_profile_file_test.cpp
    robot_profile_world_test.cpp
    robot_profile_mission_test.cpp
    calibrated_robot_mission_test.cpp)
target_link_libraries(sim_tests PRIVATE ronny_sim ronny_protocol ronny_test_maze_files ronny_test_robot_calibration nlohmann_json::nlohmann_json GTest::gtest_main)
target_compile_definitions(sim_tests PRIVATE RONNY_MAZE_DIR="${RONNY_MAZE_DIR}"
                                            RONNY_ROBOT_DIR="${PROJECT_SOURCE_DIR}/resources/robots")
ronny_warnings(sim_tests)
ronny_discover_tests(sim_tests PROPERTIES TIMEOUT 1800)

