add_executable(ronny_fw_sensor_tests
  test_ir_tables.cpp
  test_ir_filter.cpp
  test_quadrature.cpp
  test_odometry.cpp
  test_reflectance.cpp
  test_sensor_unit.cpp
  test_adc_rounds.cpp)
target_link_libraries(ronny_fw_sensor_tests PRIVATE ronny_fw_sensor ronny_ir_polynomial
                                                    GTest::gtest_main)
ronny_warnings(ronny_fw_sensor_tests)
gtest_discover_tests(ronny_fw_sensor_tests TEST_PREFIX "fw_sensor.")
