# Firmware of the three ATmega1284P units.
#
# Host side: the portable cores as static libraries (ronny_fw_bus,
# ronny_fw_control, ronny_fw_sensor, ronny_fw_comm) for the tests and the
# simulator. Chip side: firmware/avr, a CMake project of its own, built with
# avr-gcc through cmake/avr-gcc.cmake as an ExternalProject; it compiles the
# very same core files (each core folder's sources.cmake).
# File by file, as the AVR images compile them, also when the rest of a
# build compiles its sources in batches (the release test builds: a unity
# build): batches let gcc -O3 inline across the cores' files and warn about
# paths the code never takes (an index its callers have bounded), and these
# small C files gain nothing from batching.
set(CMAKE_UNITY_BUILD OFF)
# Firmware headers are included by their path from here: "core/bus/bus_queue.h",
# "sim/maze.hpp", "emu/chip.hpp".
set(RONNY_FIRMWARE_INCLUDE_DIR ${CMAKE_CURRENT_SOURCE_DIR})
add_subdirectory(core/bus)
add_subdirectory(core/calibration)
add_subdirectory(core/control)
add_subdirectory(core/sensor)
add_subdirectory(core/comm)
add_subdirectory(sim)

# ---- the AVR images ----------------------------------------------------------
# Built by the normal build (target ronny_avr_images, part of ALL) and checked
# by the tests of tests/firmware/avr. RONNY_BUILD_AVR=OFF leaves them out.
if(RONNY_BUILD_AVR)
  include(ExternalProject)
  find_program(RONNY_AVR_SIZE NAMES avr-size)
  find_program(RONNY_AVR_GCC NAMES avr-gcc)
  if(NOT RONNY_AVR_GCC OR NOT RONNY_AVR_SIZE)
    message(FATAL_ERROR "avr-gcc/avr-size not found (Debian: gcc-avr binutils-avr avr-libc); "
                        "configure with -DRONNY_BUILD_AVR=OFF to build without them")
  endif()
  set(ronny_avr_binary_dir ${CMAKE_CURRENT_BINARY_DIR}/avr)
  ExternalProject_Add(ronny_avr_images
    SOURCE_DIR ${CMAKE_CURRENT_SOURCE_DIR}/avr
    BINARY_DIR ${ronny_avr_binary_dir}
    CMAKE_ARGS
      -DCMAKE_TOOLCHAIN_FILE=${PROJECT_SOURCE_DIR}/cmake/avr-gcc.cmake
      -DCMAKE_BUILD_TYPE=MinSizeRel
      -DRONNY_WERROR=${RONNY_WERROR}
      -DCMAKE_C_COMPILER_LAUNCHER=${CMAKE_C_COMPILER_LAUNCHER}
    CMAKE_CACHE_ARGS
      -DRONNY_PROTOCOL_C_SOURCES:STRING=${RONNY_PROTOCOL_C_SOURCES}
      -DRONNY_IR_TABLES_C:FILEPATH=${RONNY_IR_TABLES_C}
    INSTALL_COMMAND ""
    BUILD_ALWAYS ON
    DEPENDS ronny_ir_tables)
endif()

# ---- the emulator ---------------------------------------------------------------
# ronny-emu runs the images above on emulated chips (firmware/emu); it links
# simavr (GPL-3), so it is a program of its own that nothing else links.
if(RONNY_BUILD_AVR AND RONNY_BUILD_EMU)
  add_subdirectory(emu)
endif()
