# The helpers that tests of more than one folder use (and only those: a
# helper of one folder stays in it), one library per kind of helper.

# ronny_test_process: runs the real programs (`ronny`, `ronny-emu`) to their
# end or in the background (tests/cli, tests/firmware/emu).
add_library(ronny_test_process STATIC process_runner.hpp process_runner.cpp)
ronny_warnings(ronny_test_process)

# ronny_test_maze_files: the maze files of a folder in name order (every test
# and benchmark that runs each bundled maze).
add_library(ronny_test_maze_files STATIC maze_files.hpp maze_files.cpp)
ronny_warnings(ronny_test_maze_files)

# ronny_test_robot_calibration: a robot profile's true values as the
# calibration writes a station sends, and the robot's read-backs of them
# (tests/firmware/sim, tests/firmware/emu).
add_library(ronny_test_robot_calibration STATIC robot_calibration.hpp robot_calibration.cpp)
target_link_libraries(ronny_test_robot_calibration PUBLIC ronny::sim_world ronny::fw_sensor ronny::protocol)
ronny_warnings(ronny_test_robot_calibration)

# ronny_recording_sample_session: the scripted sample session, also the
# source of the bundled sample file (tests/recording/make_sample_recording).
add_library(ronny_recording_sample_session STATIC sample_session.hpp sample_session.cpp)
target_link_libraries(ronny_recording_sample_session PUBLIC ronny::recording ronny::protocol)
ronny_warnings(ronny_recording_sample_session)

# ronny_recording_test_files: scratch files under the build tree and
# recordings written from chunks (tests/recording, tests/cli).
add_library(ronny_recording_test_files STATIC recording_files.hpp recording_files.cpp)
target_link_libraries(ronny_recording_test_files PUBLIC ronny_recording_sample_session)
target_compile_definitions(ronny_recording_test_files PRIVATE
  RONNY_RECORDING_TEST_SCRATCH="${CMAKE_CURRENT_BINARY_DIR}/scratch")
ronny_warnings(ronny_recording_test_files)

# ronny_pose_truth: the station's pose estimate measured against the
# simulator's true pose, the simulated robot in this process and the scripted
# manual routes (tests/pose, tests/model).
add_library(ronny_pose_truth STATIC
    pose_truth.hpp pose_truth.cpp
    manual_route.hpp manual_route.cpp
    in_process_robot.hpp in_process_robot.cpp)
target_link_libraries(ronny_pose_truth PUBLIC ronny::pose ronny::sim ronny_test_process)
target_compile_definitions(ronny_pose_truth PRIVATE RONNY_MAZE_DIR="${PROJECT_SOURCE_DIR}/resources/mazes")
ronny_warnings(ronny_pose_truth)

if(NOT RONNY_BUILD_STATION)
  return()
endif()

# ronny_station_test_support: what the tests of the station's folders
# (model, link, session, widgets, station), the emulator's station test and
# the benchmarks share: the Qt event loop, robot frames, timed events, a
# pseudo-terminal pair, model snapshots, scripted sessions.
# ronny_qt_test_main: the GoogleTest main of the Qt tests (one QApplication,
# offscreen).
find_package(Qt6 REQUIRED COMPONENTS Test)
add_library(ronny_station_test_support STATIC
    event_loop.hpp event_loop.cpp
    robot_frames.hpp robot_frames.cpp
    timed_events.hpp timed_events.cpp
    pty_pair.hpp pty_pair.cpp
    stable_port_name.hpp
    model_snapshot.hpp model_snapshot.cpp
    sensor_samples.hpp sensor_samples.cpp
    exploring_session.hpp exploring_session.cpp
    session_files.hpp session_files.cpp
    test_home.hpp test_home.cpp
    log_cells.hpp
    long_session.hpp long_session.cpp
    scanned_replay.hpp scanned_replay.cpp)
target_link_libraries(ronny_station_test_support PUBLIC ronny::session ronny::link ronny::model ronny::recording
                                                        Qt6::Test GTest::gtest)
ronny_warnings(ronny_station_test_support)

add_library(ronny_qt_test_main STATIC qt_test_main.cpp)
target_link_libraries(ronny_qt_test_main PUBLIC Qt6::Widgets GTest::gtest)
ronny_warnings(ronny_qt_test_main)

# ronny_station_window_support: the whole window in a test (tests/station,
# the benchmarks): settings in a temporary file, checks of what a window
# shows, the window on a robot behind a pseudo-terminal.
add_library(ronny_station_window_support STATIC
    temporary_settings.hpp temporary_settings.cpp
    window_checks.hpp window_checks.cpp
    station_over_pty.hpp station_over_pty.cpp)
target_link_libraries(ronny_station_window_support PUBLIC ronny::station ronny_station_test_support)
ronny_warnings(ronny_station_window_support)

# ronny_station_tests(<folder> SOURCES <files...> LIBRARIES <libraries...>
#                     [SERIAL [PARALLEL_SUITES <suites...>]]): the test
# executable <folder>_tests of one station folder, its tests named
# "<folder>.<Suite>.<Test>", on Qt's offscreen platform. SERIAL runs them one
# at a time: tests that time 20 Hz streams, drive the simulated robot or a
# pseudo-terminal against the wall clock, or measure how soon the window
# answers must not compete for the CPU. PARALLEL_SUITES names the suites that
# wait only for events (a state, a file, a row) with no time in what they
# assert: those run beside other tests, the rest stay serial (a new suite
# too, until it is listed).
function(ronny_station_tests folder)
  cmake_parse_arguments(PARSE_ARGV 1 arg "SERIAL" "" "SOURCES;LIBRARIES;PARALLEL_SUITES")
  add_executable(${folder}_tests ${arg_SOURCES})
  target_link_libraries(${folder}_tests PRIVATE ${arg_LIBRARIES} ronny_station_test_support ronny_qt_test_main)
  ronny_warnings(${folder}_tests)
  set(properties ENVIRONMENT "QT_QPA_PLATFORM=offscreen" TIMEOUT 240)
  if(NOT arg_SERIAL)
    ronny_discover_tests(${folder}_tests PROPERTIES ${properties})
  elseif(NOT arg_PARALLEL_SUITES)
    ronny_discover_tests(${folder}_tests PROPERTIES ${properties} RUN_SERIAL TRUE)
  else()
    # One executable, discovered twice: the listed suites, and all but them.
    list(TRANSFORM arg_PARALLEL_SUITES APPEND ".*" OUTPUT_VARIABLE suite_patterns)
    list(JOIN suite_patterns ":" parallel_filter)
    ronny_discover_tests(${folder}_tests TEST_FILTER "${parallel_filter}" PROPERTIES ${properties})
    ronny_discover_tests(${folder}_tests TEST_FILTER "-${parallel_filter}" PROPERTIES ${properties} RUN_SERIAL TRUE)
  endif()
endfunction()

# ronny_virtual_gamepad: SDL's virtual joystick as a gamepad plugged in,
# moved and unplugged by a test (tests/gamepad, tests/station); only where
# the station was built with SDL2 (app/gamepad).
if(RONNY_HAVE_SDL2)
  find_package(SDL2 2.0.14 CONFIG REQUIRED)
  add_library(ronny_virtual_gamepad STATIC virtual_gamepad.hpp virtual_gamepad.cpp)
  target_link_libraries(ronny_virtual_gamepad PUBLIC SDL2::SDL2)
  ronny_warnings(ronny_virtual_gamepad)
endif()
