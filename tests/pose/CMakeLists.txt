# Tests of app/pose: the estimator's rules, the bounded path, the IR
# sightings, and the estimate measured against the simulator's true pose
# (in this process on every bundled maze; over a pseudo-terminal through
# `ronny export --track` on the simulator and on the emulated chips).
set(RONNY_POSE_WORK_DIR ${CMAKE_CURRENT_BINARY_DIR}/work)
file(MAKE_DIRECTORY ${RONNY_POSE_WORK_DIR})

add_executable(pose_tests
    pose_truth.cpp
    manual_route.cpp
    in_process_robot.cpp
    pty_robot.cpp
    ${PROJECT_SOURCE_DIR}/tests/cli/process_runner.cpp
    pose_estimator_test.cpp
    pose_track_test.cpp
    seen_walls_test.cpp
    truth_in_process_test.cpp
    truth_over_pty_test.cpp)
target_include_directories(pose_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/cli)
target_link_libraries(pose_tests PRIVATE ronny::pose ronny::sim ronny::recording GTest::gtest_main)
target_compile_definitions(pose_tests PRIVATE
    RONNY_CLI_PROGRAM="$<TARGET_FILE:ronny>"
    RONNY_MAZE_DIR="${PROJECT_SOURCE_DIR}/resources/mazes"
    RONNY_POSE_WORK_DIR="${RONNY_POSE_WORK_DIR}")
add_dependencies(pose_tests ronny)
# The truth over a pseudo-terminal on the emulated chips too, where the
# emulator is built.
if(TARGET ronny-emu)
  target_compile_definitions(pose_tests PRIVATE RONNY_POSE_EMULATOR)
  add_dependencies(pose_tests ronny-emu ronny_avr_images)
endif()
ronny_warnings(pose_tests)
gtest_discover_tests(pose_tests TEST_PREFIX "pose." DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
