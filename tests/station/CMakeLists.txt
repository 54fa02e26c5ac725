# Tests of app/station: the whole window around its session, over real
# pseudo-terminals and the in-process simulated robot, and the program
# itself. They run on Qt's offscreen platform, so no display is needed.
# The window's helpers are tests/support's ronny_station_window_support.

if(RONNY_HAVE_SDL2)
  set(station_gamepad_test_libraries ronny_virtual_gamepad)
endif()
ronny_station_tests(station SERIAL
  PARALLEL_SUITES CommandLine ReplayCommandLine StationSettings StationLanguageTest SwedishTexts
    TabOrder MainWindowMenus OpenFailure PortMemory GainSets MissionReport ProtocolInspector
    SensorHistory Replay SessionList SuspectFrames TuningFields
  SOURCES
    command_line_test.cpp
    station_settings_test.cpp
    menus_test.cpp
    teleop_test.cpp
    keyboard_safety_test.cpp
    held_through_stop_test.cpp
    gamepad_test.cpp
    layout_test.cpp
    tab_order_test.cpp
    open_failure_test.cpp
    tuning_test.cpp
    tuning_fields_test.cpp
    gain_sets_test.cpp
    test_runs_test.cpp
    link_loss_test.cpp
    link_health_view_test.cpp
    suspect_frames_test.cpp
    replay_window_test.cpp
    replay_scan_test.cpp
    replay_seek_in_slices_test.cpp
    session_list_test.cpp
    killed_station_test.cpp
    live_and_replay_views_test.cpp
    sim_mission_test.cpp
    mission_panel_test.cpp
    mission_report_test.cpp
    robot_marker_test.cpp
    replay_round_trip_test.cpp
    recording_failure_test.cpp
    full_disk_test.cpp
    manual_mode_over_pty_test.cpp
    port_memory_test.cpp
    station_language_test.cpp
    swedish_texts_test.cpp
  LIBRARIES ronny_station_window_support ronny_test_process ronny::version ${station_gamepad_test_libraries})
target_compile_definitions(station_tests PRIVATE RONNY_TEST_HAVE_SDL2=$<BOOL:${RONNY_HAVE_SDL2}>)
# The crash-safety test runs the real program, the manual-mode test the robot
# of `ronny sim --pty`; the layout test writes its renders (layout-WxH.png)
# into the output folder.
add_dependencies(station_tests ronny-station ronny)
ronny_test_output_folder(station_tests)
target_compile_definitions(station_tests PRIVATE
  RONNY_STATION_PROGRAM="$<TARGET_FILE:ronny-station>"
  RONNY_CLI_PROGRAM="$<TARGET_FILE:ronny>"
  RONNY_STATION_PROGRAM_DIR="$<TARGET_FILE_DIR:ronny-station>"
  RONNY_TEST_MAZE_DIR="${PROJECT_SOURCE_DIR}/resources/mazes"
  RONNY_TEST_SAMPLE_RECORDING="${PROJECT_SOURCE_DIR}/resources/recordings/sample-session.ronnyrec")

# The guided bring-up, a program of its own: the person's steps on the
# simulated 2015-measured robot (resources/robots), then every bundled maze
# with the calibration they found.
ronny_station_tests(station_bringup SERIAL
  SOURCES bringup_wizard_test.cpp
  LIBRARIES ronny_station_window_support ronny_test_maze_files)
target_compile_definitions(station_bringup_tests PRIVATE
  RONNY_TEST_MAZE_DIR="${PROJECT_SOURCE_DIR}/resources/mazes"
  RONNY_TEST_ROBOT_DIR="${PROJECT_SOURCE_DIR}/resources/robots")
if(RONNY_SANITIZE)
  target_compile_definitions(station_bringup_tests PRIVATE RONNY_SANITIZED_BUILD)
endif()

# The program itself: --version prints the project's version; a screenshot
# run on the offscreen platform writes a PNG and exits 0; bad options exit 2.
ronny_add_test(program.version COMMAND ronny-station --version)
set_tests_properties(station.program.version PROPERTIES
  ENVIRONMENT "QT_QPA_PLATFORM=offscreen"
  PASS_REGULAR_EXPRESSION "(^|\n)ronny-station ${PROJECT_VERSION}\n")
ronny_add_test(program.bad_option COMMAND ronny-station --baud fast)
set_tests_properties(station.program.bad_option PROPERTIES
  ENVIRONMENT "QT_QPA_PLATFORM=offscreen"
  PASS_REGULAR_EXPRESSION "ronny-station: --baud needs a positive whole number, not .fast.")
ronny_add_test(program.screenshot
  COMMAND sh -c "rm -f \"$1\" && \"$0\" --port \"$1.missing-port\" --screenshot \"$1\" --after 0.5 && test -s \"$1\""
          $<TARGET_FILE:ronny-station> ${CMAKE_CURRENT_BINARY_DIR}/station-screenshot-test.png)
set_tests_properties(station.program.screenshot PROPERTIES
  ENVIRONMENT "QT_QPA_PLATFORM=offscreen;XDG_CONFIG_HOME=${CMAKE_CURRENT_BINARY_DIR}/program-test-config;XDG_DATA_HOME=${CMAKE_CURRENT_BINARY_DIR}/program-test-data"
  TIMEOUT 60)

# Replay from the command line: the bundled sample session opens, plays and
# is shown; a file that is no recording is refused with the reason (exit 2).
ronny_add_test(program.replay
  COMMAND sh -c "rm -f \"$1\" && \"$0\" --replay \"$2\" --screenshot \"$1\" --after 0.5 && test -s \"$1\""
          $<TARGET_FILE:ronny-station> ${CMAKE_CURRENT_BINARY_DIR}/station-replay-test.png
          ${PROJECT_SOURCE_DIR}/resources/recordings/sample-session.ronnyrec)
set_tests_properties(station.program.replay PROPERTIES
  ENVIRONMENT "QT_QPA_PLATFORM=offscreen;XDG_CONFIG_HOME=${CMAKE_CURRENT_BINARY_DIR}/program-test-config;XDG_DATA_HOME=${CMAKE_CURRENT_BINARY_DIR}/program-test-data"
  TIMEOUT 60)
# A maze that cannot be used, named on the command line of a program that is
# seen (here: one asked for a screenshot): the reason goes to stderr, the
# window stays open with it (the screenshot is written, exit 0).
ronny_add_test(program.bad_maze_keeps_the_window_open
  COMMAND sh -c "rm -f \"$1\" && \"$0\" --no-record --sim \"$1.missing.maze\" --screenshot \"$1\" --after 0.5 2>\"$1.err\" && test -s \"$1\" && grep -q 'ronny-station: Could not start the simulated robot' \"$1.err\""
          $<TARGET_FILE:ronny-station> ${CMAKE_CURRENT_BINARY_DIR}/station-bad-maze-test.png)
set_tests_properties(station.program.bad_maze_keeps_the_window_open PROPERTIES
  ENVIRONMENT "QT_QPA_PLATFORM=offscreen;XDG_CONFIG_HOME=${CMAKE_CURRENT_BINARY_DIR}/program-test-config;XDG_DATA_HOME=${CMAKE_CURRENT_BINARY_DIR}/program-test-data"
  TIMEOUT 60)
# A text file given as the maze is one clear error on stderr, not one per
# character (one line of the program's own on stderr).
ronny_add_test(program.text_file_as_maze_is_one_error
  COMMAND sh -c "rm -f \"$1\" && printf 'Dear robot,\\nplease find the goal.\\n' >\"$1.txt\" && \"$0\" --no-record --sim \"$1.txt\" --screenshot \"$1\" --after 0.5 2>\"$1.err\" && test -s \"$1\" && test \"$(grep -c '^ronny-station: ' \"$1.err\")\" -eq 1 && grep -q 'ronny-station: Could not start the simulated robot: .*:1:1: not a maze file' \"$1.err\""
          $<TARGET_FILE:ronny-station> ${CMAKE_CURRENT_BINARY_DIR}/station-text-maze-test.png)
set_tests_properties(station.program.text_file_as_maze_is_one_error PROPERTIES
  ENVIRONMENT "QT_QPA_PLATFORM=offscreen;XDG_CONFIG_HOME=${CMAKE_CURRENT_BINARY_DIR}/program-test-config;XDG_DATA_HOME=${CMAKE_CURRENT_BINARY_DIR}/program-test-data"
  TIMEOUT 60)
# A port that cannot be opened at start-up is said on stderr too, naming it;
# the window (asked for a screenshot) stays open with it (exit 0).
ronny_add_test(program.port_failure_on_stderr
  COMMAND sh -c "rm -f \"$1\" && \"$0\" --no-record --port \"$1.missing-port\" --screenshot \"$1\" --after 0.5 2>\"$1.err\" && test -s \"$1\" && grep -q \"ronny-station: .*$1.missing-port\" \"$1.err\""
          $<TARGET_FILE:ronny-station> ${CMAKE_CURRENT_BINARY_DIR}/station-port-failure-test.png)
set_tests_properties(station.program.port_failure_on_stderr PROPERTIES
  ENVIRONMENT "QT_QPA_PLATFORM=offscreen;XDG_CONFIG_HOME=${CMAKE_CURRENT_BINARY_DIR}/program-test-config;XDG_DATA_HOME=${CMAKE_CURRENT_BINARY_DIR}/program-test-data"
  TIMEOUT 60)
ronny_add_test(program.replay_not_a_recording
  COMMAND ronny-station --replay ${PROJECT_SOURCE_DIR}/docs/recording-format.md)
set_tests_properties(station.program.replay_not_a_recording PROPERTIES
  ENVIRONMENT "QT_QPA_PLATFORM=offscreen;XDG_CONFIG_HOME=${CMAKE_CURRENT_BINARY_DIR}/program-test-config;XDG_DATA_HOME=${CMAKE_CURRENT_BINARY_DIR}/program-test-data"
  PASS_REGULAR_EXPRESSION "ronny-station: cannot replay .*not a Ronny recording")

# The window under a real X server with a window manager (Xvfb + openbox,
# started by the test itself on a free display): one run per screen size,
# and a 4K screen at scale factor 2. Without an X server the tests skip and
# say why.
add_executable(station_x11_tests x_main.cpp x_server.hpp x_server.cpp x_window_test.cpp)
target_link_libraries(station_x11_tests PRIVATE ronny_station_window_support GTest::gtest)
ronny_warnings(station_x11_tests)
ronny_test_output_folder(station_x11_tests)
# A session bus that cannot exist: with none set, Qt's D-Bus thread has
# libdbus start one, which forks a multi-threaded sanitizer process, and the
# child can hang for ever on a lock another thread held at the fork.
set(x11_environment "LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_SOURCE_DIR}/x11-leak-suppressions.txt"
    "DBUS_SESSION_BUS_ADDRESS=unix:path=/nonexistent/ronny-test-no-session-bus")
foreach(screen 1024x600 1280x720 1920x1080)
  ronny_add_test(x11.${screen} COMMAND station_x11_tests ${screen})
  set_tests_properties(station.x11.${screen} PROPERTIES TIMEOUT 240 RUN_SERIAL TRUE
    ENVIRONMENT "${x11_environment}")
endforeach()
# A font 1.25 times the default, in the light and the dark palette, on the
# laptop screens.
foreach(screen 1024x600 1280x720)
  foreach(palette light dark)
    ronny_add_test(x11.${screen}_font125_${palette}
      COMMAND station_x11_tests ${screen} --font-scale 1.25 --palette ${palette})
    set_tests_properties(station.x11.${screen}_font125_${palette} PROPERTIES TIMEOUT 240 RUN_SERIAL TRUE
      ENVIRONMENT "${x11_environment}")
  endforeach()
endforeach()
# The Swedish window (longer words) on the laptop screens.
foreach(screen 1024x600 1280x720)
  ronny_add_test(x11.sv.${screen} COMMAND station_x11_tests ${screen} sv)
  set_tests_properties(station.x11.sv.${screen} PROPERTIES TIMEOUT 240 RUN_SERIAL TRUE
    ENVIRONMENT "${x11_environment}")
endforeach()
ronny_add_test(x11.3840x2160_scale2 COMMAND station_x11_tests 3840x2160)
set_tests_properties(station.x11.3840x2160_scale2 PROPERTIES TIMEOUT 240 RUN_SERIAL TRUE
  ENVIRONMENT "QT_SCALE_FACTOR=2;${x11_environment}")

# The Swedish translation covers every text lupdate finds in the station's
# sources, and the .ts in the tree is current (translations_check.cmake).
if(RONNY_HAVE_TRANSLATIONS)
  ronny_add_test(translations_current
    COMMAND ${CMAKE_COMMAND} -DLUPDATE=$<TARGET_FILE:Qt6::lupdate>
            -DSOURCES_LIST=${PROJECT_BINARY_DIR}/station_translated_sources.lst
            -DOUTPUT_DIR=${CMAKE_CURRENT_BINARY_DIR}/translations-check
            "-DTS_FILES=${RONNY_STATION_TS_FILES}"
            -P ${CMAKE_CURRENT_SOURCE_DIR}/translations_check.cmake)
endif()
