# ronny-emu: the three unchanged AVR images (firmware/avr) on emulated
# ATmega1284Ps, wired as the 2015 board to each other (one I2C bus), to the
# simulated world (firmware/sim) and to a pseudo-terminal (docs/emulator.md).
#
# ronny_emu_bus  the I2C wires and the TWI model (plain C++, no simavr)
# ronny_emu      the emulated chips and board (simavr's CPU core, our peripherals)
# ronny-emu      the program; `ronny emu` and `ronny mission --emulated` run it
#
# The source lists are in sources.cmake (the fuzz targets compile them too).
#
# simavr is GPL-3: only ronny-emu and its tests link it, nothing of the
# MIT-licensed programs does, and the packages leave it out (packaging/README.md).
find_package(PkgConfig)
if(PKG_CONFIG_FOUND)
  pkg_check_modules(SIMAVR IMPORTED_TARGET simavr)
endif()
if(NOT SIMAVR_FOUND)
  message(WARNING "simavr not found (Debian: libsimavr-dev libelf-dev): ronny-emu is not built")
  return()
endif()

include(${CMAKE_CURRENT_SOURCE_DIR}/sources.cmake)
add_library(ronny_emu_bus STATIC ${RONNY_EMU_BUS_SOURCES})
add_library(ronny::emu_bus ALIAS ronny_emu_bus)
target_include_directories(ronny_emu_bus PUBLIC ${RONNY_FIRMWARE_INCLUDE_DIR})
ronny_warnings(ronny_emu_bus)
# Three chips run instruction by instruction: the peripheral models are on
# that path, so they are optimised in every build (sanitizers stay on).
target_compile_options(ronny_emu_bus PRIVATE -O2)

add_library(ronny_emu STATIC ${RONNY_EMU_SOURCES})
add_library(ronny::emu ALIAS ronny_emu)
target_include_directories(ronny_emu SYSTEM PRIVATE ${SIMAVR_INCLUDE_DIRS})
target_link_libraries(ronny_emu PUBLIC ronny_emu_bus ronny_sim_world PRIVATE PkgConfig::SIMAVR)
ronny_warnings(ronny_emu)
target_compile_options(ronny_emu PRIVATE -O2)

# simavr's leaks, told to the sanitizer build's leak checker: an object
# library, since every program that links the emulator must hold the hook
# itself (from a static library the linker would leave it out).
add_library(ronny_emu_leak_suppressions OBJECT ${RONNY_EMU_LEAK_SUPPRESSION_SOURCES})
add_library(ronny::emu_leak_suppressions ALIAS ronny_emu_leak_suppressions)
ronny_warnings(ronny_emu_leak_suppressions)

# The images ronny-emu runs unless told otherwise, in its data folder
# (share/ronny/firmware beside bin/, as the programs find their data:
# app/os/program_folder.hpp). Staged in the build tree only: ronny-emu is
# not installed.
set(ronny_emu_image_folder ${RONNY_BUILD_DATA_DIR}/firmware)
set(ronny_emu_images)
foreach(unit control sensor comm)
  list(APPEND ronny_emu_images ${PROJECT_BINARY_DIR}/firmware/avr/ronny_${unit}.elf)
endforeach()
add_custom_target(ronny_emu_images ALL
  COMMAND ${CMAKE_COMMAND} -E make_directory ${ronny_emu_image_folder}
  COMMAND ${CMAKE_COMMAND} -E copy_if_different ${ronny_emu_images} ${ronny_emu_image_folder}
  COMMENT "The AVR images in the data folder of ronny-emu"
  VERBATIM)
add_dependencies(ronny_emu_images ronny_avr_images)

# The program. It sits beside `ronny`, which runs it for `ronny emu` and
# `ronny mission --emulated`; the pseudo-terminal (ronny::os) and the maze
# argument (ronny::sim_maze) are those of `ronny sim`.
find_package(nlohmann_json 3.10 REQUIRED)
add_executable(ronny-emu ${RONNY_EMU_PROGRAM_SOURCES})
target_link_libraries(ronny-emu PRIVATE ronny_emu ronny_emu_leak_suppressions ronny::sim ronny::recording ronny::os
                                        ronny::version nlohmann_json::nlohmann_json)
set_target_properties(ronny-emu PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${RONNY_BUILD_BIN_DIR})
add_dependencies(ronny-emu ronny_emu_images)
ronny_warnings(ronny-emu)
