# Checks of the AVR images themselves (firmware/avr), read back with
# avr-objdump: no recursion anywhere in their call graphs, and a stack bound
# that fits the chip. A small image with recursion of its own proves the
# check finds it.
if(NOT RONNY_BUILD_AVR)
  return()
endif()

set(recursive_source ${CMAKE_CURRENT_SOURCE_DIR}/images/recursive_states.c)
set(recursive_image ${CMAKE_CURRENT_BINARY_DIR}/recursive_states.elf)
# The real images' code generation and link: -Os, a section per function,
# relocations kept.
add_custom_command(OUTPUT ${recursive_image}
  COMMAND ${RONNY_AVR_GCC} -mmcu=atmega1284p -Os -ffunction-sections -fdata-sections
          -Wl,--gc-sections -Wl,--emit-relocs -Wall -Wextra -o ${recursive_image} ${recursive_source}
  DEPENDS ${recursive_source}
  COMMENT "Test image with recursion"
  VERBATIM)
add_custom_target(firmware_avr_test_images DEPENDS ${recursive_image})

add_executable(firmware_avr_tests
  avr_image.cpp
  call_graph.cpp
  call_graph_test.cpp)
target_link_libraries(firmware_avr_tests PRIVATE GTest::gtest_main)
target_compile_definitions(firmware_avr_tests PRIVATE
  RONNY_AVR_OBJDUMP="${RONNY_AVR_OBJDUMP}"
  RONNY_AVR_IMAGE_DIR="${PROJECT_BINARY_DIR}/firmware/avr"
  RONNY_AVR_RECURSIVE_IMAGE="${recursive_image}")
add_dependencies(firmware_avr_tests ronny_avr_images firmware_avr_test_images)
ronny_warnings(firmware_avr_tests)
gtest_discover_tests(firmware_avr_tests TEST_PREFIX "fw_avr.")
