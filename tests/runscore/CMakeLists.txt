# Tests of app/runscore: the regulator's error by the 2015 rules, the straight
# stretches of scripted odometry, the scores of scripted runs, and runs of
# the simulated robot with different gains.
add_executable(runscore_tests
    simulated_run.hpp simulated_run.cpp
    relay_period.hpp
    wall_error_test.cpp
    straight_finder_test.cpp
    run_scorer_test.cpp
    run_trace_test.cpp
    simulated_runs_test.cpp)
target_link_libraries(runscore_tests PRIVATE ronny::runscore ronny::sim GTest::gtest_main)
target_compile_definitions(runscore_tests PRIVATE RONNY_MAZE_DIR="${PROJECT_SOURCE_DIR}/resources/mazes")
ronny_warnings(runscore_tests)
ronny_discover_tests(runscore_tests)
