# The ATmega1284P images of the three units, built with avr-gcc.
#
# A CMake project of its own: the main build configures it as an
# ExternalProject (firmware/CMakeLists.txt) with the toolchain file
# cmake/avr-gcc.cmake and passes
#   RONNY_PROTOCOL_C_SOURCES  the protocol library's C files (app/protocol)
#   RONNY_IR_TABLES_C         the IR tables generated on the host
# Standalone:
#   cmake -S firmware/avr -B build-avr -DCMAKE_TOOLCHAIN_FILE=cmake/avr-gcc.cmake \
#         -DRONNY_IR_TABLES_C=<build>/firmware/core/sensor/generated/ir_tables.c
#
# For a unit folder (firmware/avr/<unit>/CMakeLists.txt):
# - Link nothing by hand: ronny_avr_image() links `ronny_avr_common`, the
#   library of everything the units share: the protocol library, the bus
#   layer (firmware/core/bus: addresses, queues, retry rule, byte ring), the
#   calibration block (firmware/core/calibration) and the drivers in
#   firmware/avr/common (twi.h, uart.h, avr_atomic.h, avr_flash.h,
#   avr_eeprom.h). Its include directories come with it: app/ and firmware/,
#   from which every header is included by its path ("avr/common/twi.h",
#   "avr/control/control_hardware.h", "core/bus/bus_queue.h"). The millisecond
#   clock (clock.h) is the unit's own choice of timer: list
#   ${RONNY_AVR_COMMON_DIR}/clock.c (Timer3) or clock_timer2.c (Timer2).
# - Make the image with
#     include(${RONNY_FIRMWARE_DIR}/core/<unit>/sources.cmake)
#     ronny_avr_image(<unit> <F_CPU in Hz> main.c ${RONNY_AVR_COMMON_DIR}/clock.c ...
#                     ${RONNY_FW_<UNIT>_SOURCES})
#   which builds ronny_<unit>.elf, ronny_<unit>.hex (Intel HEX, flash only)
#   and ronny_<unit>.size.txt (avr-size output) in this build folder, with
#   F_CPU defined for the image's sources. The control unit: <unit> control,
#   F_CPU 20000000.
cmake_minimum_required(VERSION 3.22)
project(ronny_avr LANGUAGES C)

if(NOT CMAKE_C_COMPILER_ID STREQUAL "GNU" OR NOT CMAKE_SYSTEM_PROCESSOR STREQUAL "avr")
  message(FATAL_ERROR "firmware/avr needs avr-gcc: configure with "
                      "-DCMAKE_TOOLCHAIN_FILE=<repo>/cmake/avr-gcc.cmake")
endif()

get_filename_component(RONNY_SOURCE_ROOT ${CMAKE_CURRENT_SOURCE_DIR}/../.. ABSOLUTE)
set(RONNY_FIRMWARE_DIR ${RONNY_SOURCE_ROOT}/firmware)
set(RONNY_AVR_COMMON_DIR ${CMAKE_CURRENT_SOURCE_DIR}/common)

set(CMAKE_C_STANDARD 99)
set(CMAKE_C_STANDARD_REQUIRED ON)
set(CMAKE_C_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE MinSizeRel)
endif()

# The same warnings as the host build (errors with RONNY_WERROR, as there);
# every function and object in its own section so the linker drops what no
# unit uses. No switch-to-table conversion: on the AVR such tables (.rodata)
# would be copied to RAM; compare chains and jump tables stay in flash.
# The link keeps its relocations in the .elf (not in the .hex, nor in flash)
# so the image checks in tests/firmware/avr can tell a function pointer from
# a number that happens to equal a function's address.
option(RONNY_WERROR "Treat compiler warnings as errors" OFF)
add_compile_options(-Os -Wall -Wextra -pedantic -ffunction-sections -fdata-sections
                    -fno-tree-switch-conversion $<$<BOOL:${RONNY_WERROR}>:-Werror>)
add_link_options(-Wl,--gc-sections -Wl,--emit-relocs)

# ---- the protocol library ---------------------------------------------------
if(NOT RONNY_PROTOCOL_C_SOURCES)
  file(GLOB RONNY_PROTOCOL_C_SOURCES ${RONNY_SOURCE_ROOT}/app/protocol/*.c)
endif()
# The display names of messages, modules and errors are for people: the
# units never print, so they stay out.
list(FILTER RONNY_PROTOCOL_C_SOURCES EXCLUDE REGEX "ronny_names\\.c$")

# ---- ronny_avr_common: what every unit links ----------------------------------
include(${RONNY_FIRMWARE_DIR}/core/bus/sources.cmake)
include(${RONNY_FIRMWARE_DIR}/core/calibration/sources.cmake)
add_library(ronny_avr_common STATIC
  ${RONNY_PROTOCOL_C_SOURCES}
  ${RONNY_FW_BUS_SOURCES}
  ${RONNY_FW_CALIBRATION_SOURCES}
  ${RONNY_AVR_COMMON_DIR}/avr_eeprom.c
  ${RONNY_AVR_COMMON_DIR}/twi.c
  ${RONNY_AVR_COMMON_DIR}/uart.c)
# Headers are included by folder from app/ ("protocol/ronny_protocol.h") and
# from firmware/ ("core/bus/bus_queue.h", "avr/common/twi.h").
target_include_directories(ronny_avr_common PUBLIC
  ${RONNY_SOURCE_ROOT}/app
  ${RONNY_FIRMWARE_DIR})
# Protocol and core tables go to flash (app/protocol/ronny_flash.h).
target_compile_definitions(ronny_avr_common PUBLIC [[RONNY_FLASH_HEADER="avr/common/avr_flash.h"]])
# A unit never sees 4 GiB of one stream: 16-bit decoder offsets and counts
# (ronny_protocol.h).
target_compile_definitions(ronny_avr_common PUBLIC RONNY_STREAM_COUNT_BITS=16)

# ---- images --------------------------------------------------------------------
find_program(AVR_OBJCOPY NAMES avr-objcopy REQUIRED)
find_program(AVR_SIZE NAMES avr-size REQUIRED)
# The project's budget per image (the chip has 128 KiB flash and 16 KiB RAM).
set(RONNY_AVR_FLASH_LIMIT 32768 CACHE STRING "Flash budget per image, bytes")
set(RONNY_AVR_RAM_LIMIT 4096 CACHE STRING "RAM budget (data + bss) per image, bytes")

# ronny_avr_image(<name> <F_CPU> <sources>...): see the top of this file.
function(ronny_avr_image name f_cpu)
  set(target ronny_${name})
  add_executable(${target} ${ARGN})
  set_target_properties(${target} PROPERTIES SUFFIX ".elf"
                        RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
  target_compile_definitions(${target} PRIVATE F_CPU=${f_cpu}UL)
  target_link_libraries(${target} PRIVATE ronny_avr_common)
  target_link_options(${target} PRIVATE -Wl,-Map=${PROJECT_BINARY_DIR}/${target}.map)
  set(hex ${PROJECT_BINARY_DIR}/${target}.hex)
  set(size ${PROJECT_BINARY_DIR}/${target}.size.txt)
  add_custom_command(TARGET ${target} POST_BUILD
    COMMAND ${AVR_OBJCOPY} -O ihex -R .eeprom -R .fuse -R .lock -R .signature
            $<TARGET_FILE:${target}> ${hex}
    COMMAND ${CMAKE_COMMAND} -DAVR_SIZE=${AVR_SIZE} -DIMAGE_DIR=${PROJECT_BINARY_DIR}
            -DIMAGES=${name} -DFLASH_LIMIT=${RONNY_AVR_FLASH_LIMIT}
            -DRAM_LIMIT=${RONNY_AVR_RAM_LIMIT} -DREPORT=${size} -DCHECK=OFF
            -P ${RONNY_AVR_COMMON_DIR}/avr_size.cmake
    COMMENT "ronny_${name}: Intel HEX and avr-size"
    VERBATIM)
endfunction()

# A unit folder that is still empty is skipped here (the ctest test
# firmware.avr.image_size then fails on the missing image); adding its
# CMakeLists.txt re-runs this configuration.
foreach(unit control sensor comm)
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS
               ${CMAKE_CURRENT_SOURCE_DIR}/${unit})
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${unit}/CMakeLists.txt)
    add_subdirectory(${unit})
  endif()
endforeach()
