# Tests of firmware/core/bus.
add_executable(firmware_bus_tests
  bus_address_test.cpp
  bus_queue_test.cpp
  bus_transmit_test.cpp
  byte_ring_test.cpp)
target_link_libraries(firmware_bus_tests PRIVATE ronny_fw_bus GTest::gtest_main)
ronny_warnings(firmware_bus_tests)
ronny_discover_tests(firmware_bus_tests)
