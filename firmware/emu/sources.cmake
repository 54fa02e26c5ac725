# The emulator's sources, listed once for this folder's libraries and program
# (CMakeLists.txt here) and the fuzz targets (tests/fuzz/project), which
# compile the libraries' whole lists with clang: a new file is added to its
# list here and reaches both.
#
# ronny_emu_bus: the I2C wires and the TWI model (plain C++, no simavr).
set(RONNY_EMU_BUS_SOURCES
    ${CMAKE_CURRENT_LIST_DIR}/i2c_wire.cpp
    ${CMAKE_CURRENT_LIST_DIR}/i2c_monitor.cpp
    ${CMAKE_CURRENT_LIST_DIR}/twi_controller.cpp)
# ronny_emu: the emulated chips and board (simavr's CPU core, our peripherals).
set(RONNY_EMU_SOURCES
    ${CMAKE_CURRENT_LIST_DIR}/elf_image.cpp
    ${CMAKE_CURRENT_LIST_DIR}/chip.cpp
    ${CMAKE_CURRENT_LIST_DIR}/idle_loop.cpp
    ${CMAKE_CURRENT_LIST_DIR}/gpio.cpp
    ${CMAKE_CURRENT_LIST_DIR}/timer.cpp
    ${CMAKE_CURRENT_LIST_DIR}/adc.cpp
    ${CMAKE_CURRENT_LIST_DIR}/analog_comparator.cpp
    ${CMAKE_CURRENT_LIST_DIR}/usart.cpp
    ${CMAKE_CURRENT_LIST_DIR}/twi_port.cpp
    ${CMAKE_CURRENT_LIST_DIR}/eeprom.cpp
    ${CMAKE_CURRENT_LIST_DIR}/chip_peripherals.cpp
    ${CMAKE_CURRENT_LIST_DIR}/pin_signals.cpp
    ${CMAKE_CURRENT_LIST_DIR}/pc_serial_line.cpp
    ${CMAKE_CURRENT_LIST_DIR}/emulated_robot.cpp
    ${CMAKE_CURRENT_LIST_DIR}/emulated_mission.cpp)
# simavr's leaks, told to the sanitizer's leak checker (an object library).
set(RONNY_EMU_LEAK_SUPPRESSION_SOURCES
    ${CMAKE_CURRENT_LIST_DIR}/lsan_suppressions.cpp)
# The program ronny-emu: its command line (the fuzz targets compile it: a
# file it calls goes in this list or a library's) and the rest.
set(RONNY_EMU_ARGUMENTS_SOURCES
    ${CMAKE_CURRENT_LIST_DIR}/emu_arguments.cpp)
set(RONNY_EMU_PROGRAM_SOURCES ${RONNY_EMU_ARGUMENTS_SOURCES}
    ${CMAKE_CURRENT_LIST_DIR}/emu_main.cpp
    ${CMAKE_CURRENT_LIST_DIR}/emu_serve.cpp
    ${CMAKE_CURRENT_LIST_DIR}/emu_mission_command.cpp
    ${CMAKE_CURRENT_LIST_DIR}/emu_run.cpp
    ${CMAKE_CURRENT_LIST_DIR}/emu_bench.cpp)
