# Tests of app/pose: the estimator's rules, the bounded path, the IR
# sightings, and the estimate measured against the simulator's true pose
# (in this process on every bundled maze; over a pseudo-terminal through
# `ronny export --track` on the simulator and on the emulated chips).
add_executable(pose_tests
    pty_robot.cpp
    pose_estimator_test.cpp
    pose_track_test.cpp
    seen_walls_test.cpp
    truth_in_process_test.cpp
    truth_over_pty_test.cpp)
target_link_libraries(pose_tests PRIVATE ronny_pose_truth ronny::recording GTest::gtest_main)
target_compile_definitions(pose_tests PRIVATE
    RONNY_CLI_PROGRAM="$<TARGET_FILE:ronny>"
    RONNY_MAZE_DIR="${PROJECT_SOURCE_DIR}/resources/mazes")
ronny_test_output_folder(pose_tests)
add_dependencies(pose_tests ronny)
# The truth over a pseudo-terminal on the emulated chips too, where the
# emulator is built.
if(TARGET ronny-emu)
  target_compile_definitions(pose_tests PRIVATE RONNY_POSE_EMULATOR)
  add_dependencies(pose_tests ronny-emu ronny_avr_images)
endif()
ronny_warnings(pose_tests)
# The runs over a pseudo-terminal take their time in real time (a minute's
# drive, a whole mission), mostly waiting. They run alone: the manual route
# steers by the wall clock over the pty, and beside other tests the emulated
# robot fell behind it (its route failed in 2 of 3 runs under a parallel
# ctest, passed alone).
ronny_discover_tests(pose_tests PROPERTIES TIMEOUT 600 RUN_SERIAL TRUE)
