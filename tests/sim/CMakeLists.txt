# Tests of the simulator (firmware/sim) and of `ronny maze|sim|mission`.
set(RONNY_MAZE_DIR ${PROJECT_SOURCE_DIR}/resources/mazes)
find_package(nlohmann_json 3.10 REQUIRED)

add_executable(ronny_sim_maze_tests
    maze_file_test.cpp
    maze_check_test.cpp
    maze_generate_test.cpp
    bundled_mazes_test.cpp)
target_link_libraries(ronny_sim_maze_tests PRIVATE ronny_sim_maze GTest::gtest_main)
target_compile_definitions(ronny_sim_maze_tests PRIVATE RONNY_MAZE_DIR="${RONNY_MAZE_DIR}")
ronny_warnings(ronny_sim_maze_tests)
gtest_discover_tests(ronny_sim_maze_tests TEST_PREFIX "sim.")

add_executable(ronny_sim_world_tests
    drive_train_test.cpp
    world_test.cpp
    robot_frame_test.cpp
    i2c_bus_test.cpp
    uart_link_test.cpp)
target_link_libraries(ronny_sim_world_tests PRIVATE ronny_sim GTest::gtest_main)
ronny_warnings(ronny_sim_world_tests)
gtest_discover_tests(ronny_sim_world_tests TEST_PREFIX "sim.")

add_executable(ronny_sim_simulation_tests simulation_test.cpp reports_test.cpp)
target_link_libraries(ronny_sim_simulation_tests PRIVATE ronny_sim GTest::gtest_main)
ronny_warnings(ronny_sim_simulation_tests)
gtest_discover_tests(ronny_sim_simulation_tests TEST_PREFIX "sim.")

# The missions: slow in the sanitizer build (a few minutes), so each suite is
# its own test and ctest -j runs them side by side.
add_executable(ronny_sim_mission_tests mission_test.cpp)
target_link_libraries(ronny_sim_mission_tests PRIVATE ronny_sim GTest::gtest_main)
target_compile_definitions(ronny_sim_mission_tests PRIVATE RONNY_MAZE_DIR="${RONNY_MAZE_DIR}")
ronny_warnings(ronny_sim_mission_tests)
gtest_discover_tests(ronny_sim_mission_tests TEST_PREFIX "sim." DISCOVERY_TIMEOUT 30
                     PROPERTIES TIMEOUT 1800)

# The `ronny` tool's simulator commands, run as a user would.
if(TARGET ronny)
  add_executable(ronny_sim_cli_tests sim_pty_test.cpp cli_commands_test.cpp
                 ${PROJECT_SOURCE_DIR}/tests/cli/process_runner.cpp)
  target_include_directories(ronny_sim_cli_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/cli)
  target_link_libraries(ronny_sim_cli_tests PRIVATE ronny_protocol ronny_sim_maze nlohmann_json::nlohmann_json
                                                    GTest::gtest_main)
  target_compile_definitions(ronny_sim_cli_tests PRIVATE RONNY_CLI_PATH="$<TARGET_FILE:ronny>"
                                                         RONNY_MAZE_DIR="${RONNY_MAZE_DIR}")
  add_dependencies(ronny_sim_cli_tests ronny)
  ronny_warnings(ronny_sim_cli_tests)
  gtest_discover_tests(ronny_sim_cli_tests TEST_PREFIX "sim.")
endif()

# A benchmark, not a test: ronny_sim_benchmark resources/mazes (build it in
# Release for meaningful figures).
if(RONNY_BUILD_BENCHMARKS)
  add_executable(ronny_sim_benchmark sim_benchmark.cpp)
  target_link_libraries(ronny_sim_benchmark PRIVATE ronny_sim)
  ronny_warnings(ronny_sim_benchmark)
endif()
