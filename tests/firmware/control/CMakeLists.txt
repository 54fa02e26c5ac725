add_executable(ronny_fw_control_tests
  control_test_io.cpp
  test_balance.cpp
  test_drive.cpp
  test_flood_fill.cpp
  test_manual.cpp
  test_messages.cpp
  test_motion.cpp
  test_navigate.cpp
  test_regulator.cpp
  test_return.cpp
  test_map_resend.cpp
  test_search.cpp)
target_link_libraries(ronny_fw_control_tests PRIVATE ronny_fw_control GTest::gtest_main)
ronny_warnings(ronny_fw_control_tests)
gtest_discover_tests(ronny_fw_control_tests TEST_PREFIX "fw_control.")
