# Tests of app/bringup: each step's arithmetic against known truths (the
# 2015-measured robot's turn, the simulator's tape voltages, an IR sensor
# of a known spread), the calibration files on disk, and the paced write and
# read-back against the simulated robot's real firmware cores.
add_executable(bringup_tests
    simulated_transfer.hpp simulated_transfer.cpp
    calibration_file_test.cpp
    steps_test.cpp
    ir_steps_test.cpp
    calibration_transfer_test.cpp)
target_link_libraries(bringup_tests PRIVATE ronny::bringup ronny::sim GTest::gtest_main)
target_compile_definitions(bringup_tests PRIVATE RONNY_MAZE_DIR="${PROJECT_SOURCE_DIR}/resources/mazes"
                                                 RONNY_ROBOT_DIR="${PROJECT_SOURCE_DIR}/resources/robots")
ronny_warnings(bringup_tests)
ronny_discover_tests(bringup_tests)
