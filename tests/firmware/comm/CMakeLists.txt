add_executable(ronny_fw_comm_tests
  test_pc_frame_reader.cpp
  test_relay.cpp
  test_comm_unit.cpp
  test_sensor_to_pc.cpp)
target_link_libraries(ronny_fw_comm_tests PRIVATE ronny_fw_comm ronny_fw_sensor GTest::gtest_main)
ronny_warnings(ronny_fw_comm_tests)
gtest_discover_tests(ronny_fw_comm_tests TEST_PREFIX "fw_comm.")
