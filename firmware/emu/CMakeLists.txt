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
