# Tests of firmware/core/comm.
add_executable(firmware_comm_tests
  pc_frame_reader_test.cpp
  relay_test.cpp
  comm_unit_test.cpp
  sensor_to_pc_test.cpp)
target_link_libraries(firmware_comm_tests PRIVATE ronny_fw_comm ronny_fw_sensor GTest::gtest_main)
ronny_warnings(firmware_comm_tests)
ronny_discover_tests(firmware_comm_tests)
