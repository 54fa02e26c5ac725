# Tests of app/mission: the score against hand-computed cases, the phase
# inference and the tracker on sessions written out by hand, and whole
# simulated missions in both dialects against the simulator's judge.
add_executable(mission_tests
    event_script.cpp
    robot_2015_stream.cpp
    score_test.cpp
    phase_inference_test.cpp
    mission_tracker_test.cpp
    simulated_missions_test.cpp
    recording_report_test.cpp)
target_link_libraries(mission_tests PRIVATE ronny::mission ronny::sim ronny_test_maze_files GTest::gtest_main)
target_compile_definitions(mission_tests PRIVATE RONNY_MAZE_DIR="${PROJECT_SOURCE_DIR}/resources/mazes")
ronny_warnings(mission_tests)
gtest_discover_tests(mission_tests TEST_PREFIX "mission." DISCOVERY_TIMEOUT 60)
if(RONNY_SANITIZE)
  # The generated mazes run their first seeds only (simulated_missions_test.cpp).
  target_compile_definitions(mission_tests PRIVATE RONNY_SANITIZED_BUILD)
endif()
