# Tests of firmware/core/control (and its mission/).
add_executable(firmware_control_tests
  control_test_io.cpp
  balance_test.cpp
  calibration_test.cpp
  drive_test.cpp
  flood_fill_test.cpp
  manual_test.cpp
  messages_test.cpp
  phase_test.cpp
  motion_test.cpp
  navigate_test.cpp
  regulator_test.cpp
  return_test.cpp
  map_resend_test.cpp
  search_test.cpp
  start_button_test.cpp
  readings_test.cpp)
target_link_libraries(firmware_control_tests PRIVATE ronny_fw_control GTest::gtest_main)
ronny_warnings(firmware_control_tests)
ronny_discover_tests(firmware_control_tests)
