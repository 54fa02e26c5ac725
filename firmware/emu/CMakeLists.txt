# ronny-emu: the three unchanged AVR images (firmware/avr) on emulated
# ATmega1284Ps, wired as the 2015 board to each other (one I2C bus), to the
# simulated world (firmware/sim) and to a pseudo-terminal (docs/emulator.md).
#
# ronny_emu_bus  the I2C wires and the TWI model (plain C++, no simavr)
# ronny_emu      the emulated chips and board (simavr's CPU core, our peripherals)
# ronny-emu      the program; `ronny emu` and `ronny mission --emulated` run it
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

add_library(ronny_emu_bus STATIC
    i2c_wire.cpp
    i2c_monitor.cpp
    twi_controller.cpp)
target_include_directories(ronny_emu_bus PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/firmware/sim)
ronny_warnings(ronny_emu_bus)
# Three chips run instruction by instruction: the peripheral models are on
# that path, so they are optimised in every build (sanitizers stay on).
target_compile_options(ronny_emu_bus PRIVATE -O2)

add_library(ronny_emu STATIC
    elf_image.cpp
    chip.cpp
    gpio.cpp
    timer.cpp
    adc.cpp
    analog_comparator.cpp
    usart.cpp
    twi_port.cpp
    chip_peripherals.cpp
    pin_signals.cpp
    pc_serial_line.cpp
    emulated_robot.cpp
    emulated_mission.cpp)
target_include_directories(ronny_emu PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_include_directories(ronny_emu SYSTEM PRIVATE ${SIMAVR_INCLUDE_DIRS})
target_link_libraries(ronny_emu PUBLIC ronny_emu_bus ronny_sim_world PRIVATE PkgConfig::SIMAVR)
ronny_warnings(ronny_emu)
target_compile_options(ronny_emu PRIVATE -O2)

# Every program that links the emulator takes this file too (simavr's leaks).
set(RONNY_EMU_LSAN_SOURCE ${CMAKE_CURRENT_SOURCE_DIR}/lsan_suppressions.cpp CACHE INTERNAL "")

# The program. It sits beside `ronny`, which runs it for `ronny emu` and
# `ronny mission --emulated`; the pseudo-terminal and the maze argument are
# those of `ronny sim`.
find_package(nlohmann_json 3.10 REQUIRED)
add_executable(ronny-emu
    emu_main.cpp
    emu_arguments.cpp
    emu_serve.cpp
    emu_mission_command.cpp
    emu_run.cpp
    emu_bench.cpp
    ${PROJECT_SOURCE_DIR}/app/cli/pseudo_terminal.cpp
    ${PROJECT_SOURCE_DIR}/app/cli/maze_argument.cpp
    ${RONNY_EMU_LSAN_SOURCE})
target_include_directories(ronny-emu PRIVATE ${PROJECT_SOURCE_DIR}/app)
target_link_libraries(ronny-emu PRIVATE ronny_emu ronny::sim ronny::version nlohmann_json::nlohmann_json)
target_compile_definitions(ronny-emu PRIVATE
    RONNY_EMU_DEFAULT_IMAGE_DIR="${PROJECT_BINARY_DIR}/firmware/avr"
    RONNY_EMU_MAZE_DIR="${PROJECT_SOURCE_DIR}/resources/mazes")
set_target_properties(ronny-emu PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${RONNY_BUILD_BIN_DIR})
add_dependencies(ronny-emu ronny_avr_images)
ronny_warnings(ronny-emu)
