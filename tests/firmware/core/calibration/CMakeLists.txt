# Tests of firmware/core/calibration: the block in EEPROM (blank, damaged,
# written, read back), with the control unit's layout as the example.
add_executable(firmware_calibration_tests calibration_block_test.cpp)
target_link_libraries(firmware_calibration_tests PRIVATE ronny_fw_control ronny_fw_calibration GTest::gtest_main)
ronny_warnings(firmware_calibration_tests)
ronny_discover_tests(firmware_calibration_tests)
