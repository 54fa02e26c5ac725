# Tests of the ground station (issue 5). They run on Qt's offscreen platform
# (test_main.cpp sets it), so no display is needed.
if(NOT RONNY_BUILD_STATION)
  return()
endif()
find_package(Qt6 REQUIRED COMPONENTS Test)
set(CMAKE_AUTOMOC ON)

add_library(ronny_station_test_support STATIC
  pty_pair.hpp pty_pair.cpp
  station_test_support.hpp station_test_support.cpp
  station_fixture.hpp station_fixture.cpp
  model_snapshot.hpp model_snapshot.cpp
  long_session.hpp long_session.cpp)
target_include_directories(ronny_station_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(ronny_station_test_support PUBLIC ronny_station Qt6::Test GTest::gtest)
ronny_warnings(ronny_station_test_support)

add_executable(ronny_station_tests
  test_main.cpp
  test_map_model.cpp
  test_map_view.cpp
  test_station_models.cpp
  test_link_stats.cpp
  test_command_line.cpp
  test_tuning.cpp
  test_teleop.cpp
  test_serial_link.cpp
  test_sensor_panel.cpp
  test_serial_error_advice.cpp
  test_about_dialog.cpp
  test_session_recording.cpp
  test_replay.cpp
  test_sensor_plot.cpp
  test_protocol_inspector.cpp)
target_link_libraries(ronny_station_tests PRIVATE ronny_station_test_support)
# The crash-safety test runs the real program.
add_dependencies(ronny_station_tests ronny-station)
target_compile_definitions(ronny_station_tests PRIVATE
  RONNY_STATION_PROGRAM="$<TARGET_FILE:ronny-station>"
  RONNY_STATION_TEST_VERSION="${PROJECT_VERSION}")
target_compile_definitions(ronny_station_tests PRIVATE RONNY_DOCS_DIR="${PROJECT_SOURCE_DIR}/docs")
# End to end with the in-process simulated robot.
target_sources(ronny_station_tests PRIVATE test_sim_mission.cpp test_replay_round_trip.cpp)
target_compile_definitions(ronny_station_tests PRIVATE
  RONNY_TEST_MAZE_DIR="${PROJECT_SOURCE_DIR}/resources/mazes")
ronny_warnings(ronny_station_tests)
# The timing tests (20 Hz teleop) must not run beside each other.
gtest_discover_tests(ronny_station_tests
  TEST_PREFIX "station."
  DISCOVERY_TIMEOUT 60
  PROPERTIES ENVIRONMENT "QT_QPA_PLATFORM=offscreen" RUN_SERIAL TRUE TIMEOUT 240)

# Speed figures (not a test: it prints, it does not assert).
if(RONNY_BUILD_BENCHMARKS)
  add_executable(ronny_station_bench bench/station_bench.cpp bench/replay_bench.cpp bench/plot_bench.cpp)
  target_link_libraries(ronny_station_bench PRIVATE ronny_station_test_support)
  target_compile_definitions(ronny_station_bench PRIVATE
    RONNY_CLI_PATH="$<TARGET_FILE:ronny>"
    RONNY_BENCH_MAZE="${PROJECT_SOURCE_DIR}/resources/mazes/09-goal-far.txt")
  ronny_warnings(ronny_station_bench)
  add_dependencies(ronny_station_bench ronny)
endif()

# The program itself: --version prints the project's version; a screenshot
# run on the offscreen platform writes a PNG and exits 0; bad options exit 2.
add_test(NAME station.program.version COMMAND ronny-station --version)
set_tests_properties(station.program.version PROPERTIES
  ENVIRONMENT "QT_QPA_PLATFORM=offscreen"
  PASS_REGULAR_EXPRESSION "(^|\n)ronny-station ${PROJECT_VERSION}\n")
add_test(NAME station.program.bad_option COMMAND ronny-station --baud fast)
set_tests_properties(station.program.bad_option PROPERTIES
  ENVIRONMENT "QT_QPA_PLATFORM=offscreen"
  PASS_REGULAR_EXPRESSION "ronny-station: --baud needs a positive whole number, not .fast.")
add_test(NAME station.program.screenshot
  COMMAND sh -c "rm -f \"$1\" && \"$0\" --port \"$1.missing-port\" --screenshot \"$1\" --after 0.5 && test -s \"$1\""
          $<TARGET_FILE:ronny-station> ${CMAKE_CURRENT_BINARY_DIR}/station-screenshot-test.png)
set_tests_properties(station.program.screenshot PROPERTIES
  ENVIRONMENT "QT_QPA_PLATFORM=offscreen;XDG_CONFIG_HOME=${CMAKE_CURRENT_BINARY_DIR}/program-test-config;XDG_DATA_HOME=${CMAKE_CURRENT_BINARY_DIR}/program-test-data"
  TIMEOUT 60)

# Replay from the command line: the bundled sample session opens, plays and
# is shown; a file that is no recording is refused with the reason (exit 2).
add_test(NAME station.program.replay
  COMMAND sh -c "rm -f \"$1\" && \"$0\" --replay \"$2\" --screenshot \"$1\" --after 0.5 && test -s \"$1\""
          $<TARGET_FILE:ronny-station> ${CMAKE_CURRENT_BINARY_DIR}/station-replay-test.png
          ${PROJECT_SOURCE_DIR}/resources/recordings/sample-session.ronnyrec)
set_tests_properties(station.program.replay PROPERTIES
  ENVIRONMENT "QT_QPA_PLATFORM=offscreen;XDG_CONFIG_HOME=${CMAKE_CURRENT_BINARY_DIR}/program-test-config;XDG_DATA_HOME=${CMAKE_CURRENT_BINARY_DIR}/program-test-data"
  TIMEOUT 60)
add_test(NAME station.program.replay_not_a_recording
  COMMAND ronny-station --replay ${PROJECT_SOURCE_DIR}/docs/recording-format.md)
set_tests_properties(station.program.replay_not_a_recording PROPERTIES
  ENVIRONMENT "QT_QPA_PLATFORM=offscreen;XDG_CONFIG_HOME=${CMAKE_CURRENT_BINARY_DIR}/program-test-config;XDG_DATA_HOME=${CMAKE_CURRENT_BINARY_DIR}/program-test-data"
  PASS_REGULAR_EXPRESSION "ronny-station: cannot replay .*not a Ronny recording")
