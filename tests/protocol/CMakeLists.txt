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
  json_test.cpp
  decoder_differential_test.cpp)
set_target_properties(protocol_tests PROPERTIES C_STANDARD 99 C_EXTENSIONS OFF)
target_link_libraries(protocol_tests PRIVATE ronny_protocol_cpp GTest::gtest_main)
ronny_warnings(protocol_tests)
ronny_discover_tests(protocol_tests)

# The differential test once more against the library compiled with 16-bit
# stream offsets and counts, the width the AVR build chooses.
add_library(ronny_protocol_count16 STATIC ${RONNY_PROTOCOL_C_SOURCES})
target_include_directories(ronny_protocol_count16 PUBLIC ${PROJECT_SOURCE_DIR}/app)
target_compile_definitions(ronny_protocol_count16 PUBLIC RONNY_STREAM_COUNT_BITS=16)
set_target_properties(ronny_protocol_count16 PROPERTIES C_STANDARD 99 C_EXTENSIONS OFF)
ronny_warnings(ronny_protocol_count16)
add_executable(protocol_count16_tests event_log.cpp decoder_differential_test.cpp)
target_link_libraries(protocol_count16_tests PRIVATE ronny_protocol_count16 GTest::gtest_main)
ronny_warnings(protocol_count16_tests)
ronny_discover_tests(protocol_count16_tests PART count16)

# The protocol library compiled for the ATmega1284P (cmake/RonnyPortabilityChecks.cmake):
# the objects' sizes, and an image that links the decoder carries its 2 KiB
# header table in flash, not in RAM.
if(RONNY_BUILD_AVR)
  ronny_add_test(avr_object_size COMMAND ${RONNY_AVR_SIZE} --totals ${RONNY_PROTOCOL_AVR_OBJECTS})
  set(decoder_object ${RONNY_PROTOCOL_AVR_OBJECTS})
  list(FILTER decoder_object INCLUDE REGEX "/ronny_decoder\\.o$")
  ronny_add_test(avr_decoder_table_in_flash
    COMMAND ${CMAKE_COMMAND} -DAVR_OBJDUMP=${RONNY_AVR_OBJDUMP} -DELF=${decoder_object}
            -DSYMBOLS=header_rows -P ${PROJECT_SOURCE_DIR}/firmware/avr/common/avr_in_flash.cmake)
endif()
