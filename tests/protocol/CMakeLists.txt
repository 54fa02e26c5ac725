# Independent tests of the protocol library, written from the 2015 message
# table (2015 system sections 2.2 and 2.3), not from the implementation.
if(NOT TARGET ronny_protocol_cpp)
  message(WARNING "tests/protocol: ronny_protocol_cpp is not defined; protocol tests skipped")
  return()
endif()

add_executable(protocol_tests
  golden_vectors.c
  event_log.cpp
  sample_streams.cpp
  header_bits_test.cpp
  golden_test.cpp
  split_test.cpp
  resync_test.cpp
  dialect2015_test.cpp
  roundtrip_test.cpp
  json_test.cpp)
set_target_properties(protocol_tests PROPERTIES C_STANDARD 99 C_EXTENSIONS OFF)
target_include_directories(protocol_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(protocol_tests PRIVATE ronny_protocol_cpp GTest::gtest_main)
ronny_warnings(protocol_tests)
gtest_discover_tests(protocol_tests TEST_PREFIX "protocol." DISCOVERY_TIMEOUT 60)
