# Tests of firmware/core/sensor.
add_executable(firmware_sensor_tests
  ir_tables_test.cpp
  ir_filter_test.cpp
  quadrature_test.cpp
  odometry_test.cpp
  reflectance_test.cpp
  sensor_unit_test.cpp
  calibration_test.cpp
  adc_rounds_test.cpp)
target_link_libraries(firmware_sensor_tests PRIVATE ronny_fw_sensor ronny_ir_polynomial
                                                    GTest::gtest_main)
ronny_warnings(firmware_sensor_tests)
ronny_discover_tests(firmware_sensor_tests)
