# Standalone project for the libFuzzer targets, configured by
# tests/fuzz/CMakeLists.txt with clang (the main build may use gcc, which has
# no libFuzzer). It compiles the libraries' sources directly: the protocol's
# C sources and the recording format's (those that need only the C++
# standard library and POSIX).
cmake_minimum_required(VERSION 3.22)
project(ronny_fuzz LANGUAGES C CXX)

set(RONNY_APP_DIR "" CACHE PATH "The app folder (includes are by library folder)")
set(RONNY_PROTOCOL_SOURCES "" CACHE STRING "C sources of the protocol library")
set(RONNY_RECORDING_SOURCES "" CACHE STRING "Sources of the recording format")
if(NOT RONNY_APP_DIR OR NOT RONNY_PROTOCOL_SOURCES OR NOT RONNY_RECORDING_SOURCES)
  message(FATAL_ERROR "RONNY_APP_DIR, RONNY_PROTOCOL_SOURCES and RONNY_RECORDING_SOURCES must be given")
endif()
option(RONNY_WERROR "Treat compiler warnings as errors" OFF)

set(CMAKE_C_STANDARD 99)
set(CMAKE_C_EXTENSIONS OFF)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(fuzz_sanitizers -fsanitize=fuzzer,address,undefined)
set(fuzz_flags_common -fno-sanitize-recover=all -fno-omit-frame-pointer -g -O1
                      -Wall -Wextra $<$<BOOL:${RONNY_WERROR}>:-Werror> $<$<COMPILE_LANGUAGE:C>:-pedantic>)
set(tests_dir ${CMAKE_CURRENT_SOURCE_DIR}/..)
# Includes are by folder from app/ ("protocol/ronny_protocol.h") and
# firmware/ ("core/bus/bus_queue.h", "sim/maze.hpp"), as in the main build.
get_filename_component(firmware_root ${RONNY_APP_DIR}/../firmware ABSOLUTE)

# Each library's sources are compiled once, instrumented for the fuzzer
# (fuzzer-no-link), into a static library that the targets share.
set(firmware_dir ${RONNY_APP_DIR}/../firmware/core)
include(${firmware_dir}/bus/sources.cmake)
include(${firmware_dir}/comm/sources.cmake)
include(${firmware_dir}/control/sources.cmake)
include(${firmware_dir}/calibration/sources.cmake)
set(maze_dir ${RONNY_APP_DIR}/../firmware/sim)
function(fuzz_library name)
  add_library(${name} STATIC ${ARGN})
  target_include_directories(${name} PUBLIC ${RONNY_APP_DIR} ${firmware_root})
  target_compile_options(${name} PRIVATE -fsanitize=fuzzer-no-link,address,undefined ${fuzz_flags_common})
endfunction()
fuzz_library(fuzz_protocol ${RONNY_PROTOCOL_SOURCES})
fuzz_library(fuzz_protocol_cpp ${RONNY_APP_DIR}/protocol/ronny_message.cpp ${RONNY_APP_DIR}/protocol/ronny_message_json.cpp)
target_link_libraries(fuzz_protocol_cpp PUBLIC fuzz_protocol)
fuzz_library(fuzz_recording ${RONNY_RECORDING_SOURCES})
fuzz_library(fuzz_timed_decoder ${RONNY_APP_DIR}/recording/timed_decoder.cpp)
target_link_libraries(fuzz_timed_decoder PUBLIC fuzz_recording fuzz_protocol_cpp)
fuzz_library(fuzz_maze ${maze_dir}/maze.cpp ${maze_dir}/maze_file.cpp ${maze_dir}/bounded_text_file.cpp ${maze_dir}/maze_check.cpp
             ${maze_dir}/maze_paths.cpp)
fuzz_library(fuzz_fw_bus ${RONNY_FW_BUS_SOURCES})
target_link_libraries(fuzz_fw_bus PUBLIC fuzz_protocol)
fuzz_library(fuzz_fw_comm ${RONNY_FW_COMM_SOURCES})
target_link_libraries(fuzz_fw_comm PUBLIC fuzz_fw_bus)
fuzz_library(fuzz_fw_calibration ${RONNY_FW_CALIBRATION_SOURCES} ${firmware_dir}/calibration/calibration_memory.c)
target_link_libraries(fuzz_fw_calibration PUBLIC fuzz_fw_bus)
fuzz_library(fuzz_fw_control ${RONNY_FW_CONTROL_SOURCES})
target_link_libraries(fuzz_fw_control PUBLIC fuzz_fw_calibration fuzz_fw_bus)

# fuzz_target(NAME SOURCE LIBRARIES...): the libFuzzer executable NAME_fuzz.
function(fuzz_target name source)
  add_executable(${name}_fuzz ${source})
  target_link_libraries(${name}_fuzz PRIVATE ${ARGN})
  target_compile_options(${name}_fuzz PRIVATE ${fuzz_sanitizers} ${fuzz_flags_common})
  target_link_options(${name}_fuzz PRIVATE ${fuzz_sanitizers})
endfunction()
fuzz_target(decoder ${tests_dir}/decoder/decoder_fuzz.cpp fuzz_protocol)
fuzz_target(recording ${tests_dir}/recording/recording_fuzz.cpp fuzz_recording)
fuzz_target(session_files ${tests_dir}/session_files/session_files_fuzz.cpp fuzz_recording)
fuzz_target(encode ${tests_dir}/encode/encode_fuzz.cpp fuzz_protocol_cpp)
target_sources(encode_fuzz PRIVATE ${RONNY_APP_DIR}/cli/json_line.cpp)
fuzz_target(timed_decoder ${tests_dir}/timed_decoder/timed_decoder_fuzz.cpp fuzz_timed_decoder)
fuzz_target(maze ${tests_dir}/maze/maze_fuzz.cpp fuzz_maze)
fuzz_target(csv_export ${tests_dir}/csv_export/csv_export_fuzz.cpp fuzz_timed_decoder)
target_sources(csv_export_fuzz PRIVATE ${RONNY_APP_DIR}/cli/csv_rows.cpp)
# The firmware cores, from the lists their AVR images use; pc_frame_reader.c
# is the comm unit's, without the rest of that unit.
fuzz_target(pc_frames ${tests_dir}/pc_frames/pc_frames_fuzz.cpp fuzz_fw_control)
target_sources(pc_frames_fuzz PRIVATE ${firmware_dir}/comm/pc_frame_reader.c)
fuzz_target(bus_ring ${tests_dir}/bus_ring/bus_ring_fuzz.cpp fuzz_fw_bus)
fuzz_target(comm_relay ${tests_dir}/comm_relay/comm_relay_fuzz.cpp fuzz_fw_comm)

# The emulator (firmware/emu), when the main build has it (simavr found):
# its image loader, ronny-emu's command line, and the communication unit's
# USART behind the PC's serial line on a chip of simavr's core (linked as
# the system has it, uninstrumented, as the emulator links it). The include
# folders are those the main build compiles ronny-emu with.
set(RONNY_EMU_DIR "" CACHE PATH "firmware/emu, when the main build has the emulator")
set(RONNY_EMU_INCLUDE_DIRS "" CACHE STRING "The include folders of ronny-emu ('|'-separated)")
set(RONNY_DATA_FROM_PROGRAM "" CACHE STRING "Where the data folder lies relative to the programs")
if(RONNY_EMU_DIR)
  find_package(PkgConfig REQUIRED)
  pkg_check_modules(SIMAVR REQUIRED IMPORTED_TARGET simavr)
  string(REPLACE "|" ";" emu_includes "${RONNY_EMU_INCLUDE_DIRS}")
  fuzz_library(fuzz_emu_image ${RONNY_EMU_DIR}/elf_image.cpp)
  target_include_directories(fuzz_emu_image PUBLIC ${emu_includes})
  fuzz_target(elf_image ${tests_dir}/elf_image/elf_image_fuzz.cpp fuzz_emu_image)
  # The seeds' writer is a plain program (elf_image_seeds.cpp).
  add_executable(elf_image_seeds ${tests_dir}/elf_image/elf_image_seeds.cpp)
  target_compile_options(elf_image_seeds PRIVATE -Wall -Wextra $<$<BOOL:${RONNY_WERROR}>:-Werror>)

  fuzz_target(emu_arguments ${tests_dir}/emu_arguments/emu_arguments_fuzz.cpp)
  target_sources(emu_arguments_fuzz PRIVATE ${RONNY_EMU_DIR}/emu_arguments.cpp ${RONNY_APP_DIR}/os/program_folder.cpp
                 ${maze_dir}/robot_profile.cpp ${maze_dir}/robot_profile_file.cpp ${maze_dir}/robot_profile_argument.cpp)
  target_link_libraries(emu_arguments_fuzz PRIVATE fuzz_maze) # the profile file is read as the maze files are
  target_include_directories(emu_arguments_fuzz PRIVATE ${emu_includes})
  set_source_files_properties(${RONNY_APP_DIR}/os/program_folder.cpp PROPERTIES COMPILE_DEFINITIONS
    "RONNY_DATA_FROM_PROGRAM=\"${RONNY_DATA_FROM_PROGRAM}\"")

  fuzz_library(fuzz_emu_chip
      ${RONNY_EMU_DIR}/chip.cpp ${RONNY_EMU_DIR}/idle_loop.cpp ${RONNY_EMU_DIR}/chip_peripherals.cpp ${RONNY_EMU_DIR}/gpio.cpp
      ${RONNY_EMU_DIR}/timer.cpp ${RONNY_EMU_DIR}/adc.cpp ${RONNY_EMU_DIR}/analog_comparator.cpp
      ${RONNY_EMU_DIR}/usart.cpp ${RONNY_EMU_DIR}/twi_port.cpp ${RONNY_EMU_DIR}/twi_controller.cpp
      ${RONNY_EMU_DIR}/i2c_wire.cpp ${RONNY_EMU_DIR}/pc_serial_line.cpp ${RONNY_EMU_DIR}/eeprom.cpp)
  target_include_directories(fuzz_emu_chip SYSTEM PRIVATE ${SIMAVR_INCLUDE_DIRS})
  target_link_libraries(fuzz_emu_chip PUBLIC fuzz_emu_image PkgConfig::SIMAVR)
  fuzz_target(emu_usart ${tests_dir}/emu_usart/emu_usart_fuzz.cpp fuzz_emu_chip)
  target_sources(emu_usart_fuzz PRIVATE ${RONNY_EMU_DIR}/lsan_suppressions.cpp)
endif()

# The station's parts without a window, when the main build gives its
# generated headers' folder: a replay's reading of a file (app/link's
# ReplayCursor, ReplayTimeline, ReplayMarks with app/mission's tracker) and
# ronny-station's command line.
# Qt itself is linked as the system has it, uninstrumented.
set(RONNY_GENERATED_DIR "" CACHE PATH "The main build's generated headers (version/ronny_version.h)")
if(RONNY_GENERATED_DIR)
  find_package(Qt6 REQUIRED COMPONENTS Core)
  # The marks are the mission timeline (app/mission's tracker).
  set(mission_dir ${RONNY_APP_DIR}/mission)
  fuzz_library(fuzz_mission ${mission_dir}/score.cpp ${mission_dir}/phase.cpp ${mission_dir}/odometer.cpp
               ${mission_dir}/line_crossing.cpp ${mission_dir}/phase_inference.cpp ${mission_dir}/mission_map.cpp
               ${mission_dir}/timeline.cpp ${mission_dir}/mission_tracker.cpp)
  target_link_libraries(fuzz_mission PUBLIC fuzz_timed_decoder)
  fuzz_library(fuzz_replay ${RONNY_APP_DIR}/link/replay_cursor.cpp ${RONNY_APP_DIR}/link/replay_timeline.cpp
               ${RONNY_APP_DIR}/link/replay_marks.cpp ${RONNY_APP_DIR}/recording/play_clock.cpp)
  target_link_libraries(fuzz_replay PUBLIC fuzz_mission Qt6::Core)
  fuzz_target(replay ${tests_dir}/replay/replay_fuzz.cpp fuzz_replay)
  fuzz_target(station_arguments ${tests_dir}/station_arguments/station_arguments_fuzz.cpp Qt6::Core)
  target_sources(station_arguments_fuzz PRIVATE ${RONNY_APP_DIR}/station/command_line.cpp
                 ${RONNY_APP_DIR}/station/appearance_choice.cpp)
  target_include_directories(station_arguments_fuzz PRIVATE ${RONNY_APP_DIR} ${RONNY_GENERATED_DIR})
endif()
