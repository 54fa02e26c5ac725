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
ronny_discover_tests(firmware_avr_tests)

# All three images must exist and be within budget.
set(avr_common_dir ${PROJECT_SOURCE_DIR}/firmware/avr/common)
ronny_add_test(image_size
  COMMAND ${CMAKE_COMMAND} -DAVR_SIZE=${RONNY_AVR_SIZE} -DIMAGE_DIR=${PROJECT_BINARY_DIR}/firmware/avr
          -DIMAGES=control,sensor,comm -DFLASH_LIMIT=32768 -DRAM_LIMIT=4096
          -P ${avr_common_dir}/avr_size.cmake)
# The IR lookup tables (4 KiB) must be in flash, not copied to RAM.
ronny_add_test(ir_tables_in_flash
  COMMAND ${CMAKE_COMMAND} -DAVR_OBJDUMP=${RONNY_AVR_OBJDUMP}
          -DELF=${PROJECT_BINARY_DIR}/firmware/avr/ronny_sensor.elf
          -DSYMBOLS=ir_table_short,ir_table_long
          -P ${avr_common_dir}/avr_in_flash.cmake)
