# Tests of the emulator (label emu): the bus model against the datasheet's
# status codes, and the real images measured on the emulated pins.
if(NOT TARGET ronny_emu_bus)
  return()
endif()

add_executable(ronny_emu_bus_tests
    twi_test_bench.cpp
    twi_bus_test.cpp)
target_link_libraries(ronny_emu_bus_tests PRIVATE ronny_emu_bus GTest::gtest_main)
ronny_warnings(ronny_emu_bus_tests)
gtest_discover_tests(ronny_emu_bus_tests TEST_PREFIX "emu.bus." PROPERTIES LABELS emu)
