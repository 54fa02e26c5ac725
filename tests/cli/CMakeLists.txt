# Tests of app/cli: they run the real `ronny` binary, as a user would, on
# byte streams, JSON lines and recordings, and `ronny maze|sim|mission` on
# the bundled mazes (a simulated robot through a real pseudo-terminal too).
set(RONNY_CLI_WORK_DIR ${CMAKE_CURRENT_BINARY_DIR}/work)
file(MAKE_DIRECTORY ${RONNY_CLI_WORK_DIR})

add_executable(cli_tests
  cli_test.cpp
  sample_test.cpp
  recording_commands_test.cpp
  hostile_input_test.cpp
  output_failure_test.cpp
  sim_commands_test.cpp
  report_test.cpp
  report_page_test.cpp
  sim_pty_test.cpp
  calibration_command_test.cpp)
# ronny::protocol_cpp brings the C library (to build input streams) and
# nlohmann json; the recording test files write recordings from chunks;
# ronny::report_page says where the report page draws each square.
target_link_libraries(cli_tests PRIVATE ronny::protocol_cpp ronny::bringup ronny::sim ronny::report_page ronny_recording_test_files
                                        ronny_test_process ronny_test_maze_files GTest::gtest_main)
target_compile_definitions(cli_tests PRIVATE
  RONNY_CLI_PATH="$<TARGET_FILE:ronny>"
  RONNY_CLI_WORK_DIR="${RONNY_CLI_WORK_DIR}"
  RONNY_SAMPLES_DIR="${PROJECT_SOURCE_DIR}/resources/samples"
  RONNY_MAZES_DIR="${PROJECT_SOURCE_DIR}/resources/mazes")
if(RONNY_SANITIZE)
  # The generated mazes of report_test.cpp run their first seeds only.
  target_compile_definitions(cli_tests PRIVATE RONNY_SANITIZED_BUILD)
endif()
ronny_warnings(cli_tests)
# The tests run the binary: build it whenever the tests are built, and the
# bundled robot profiles it finds beside itself (`--robot 2015-measured`).
add_dependencies(cli_tests ronny ronny_bundled_robots)
ronny_discover_tests(cli_tests)
