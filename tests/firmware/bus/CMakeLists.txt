add_executable(ronny_fw_bus_tests
  test_bus_address.cpp
  test_bus_queue.cpp
  test_bus_transmit.cpp
  test_byte_ring.cpp)
target_link_libraries(ronny_fw_bus_tests PRIVATE ronny_fw_bus GTest::gtest_main)
ronny_warnings(ronny_fw_bus_tests)
gtest_discover_tests(ronny_fw_bus_tests TEST_PREFIX "fw_bus.")
