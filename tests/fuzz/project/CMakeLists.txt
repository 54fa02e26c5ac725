# Standalone project for the libFuzzer targets, configured by
# tests/fuzz/CMakeLists.txt with clang (the main build may use gcc, which has
# no libFuzzer). It compiles the libraries' sources directly, from the lists
# the libraries themselves build from (each folder's sources.cmake): a file
# added to a library reaches these targets with no change here.
cmake_minimum_required(VERSION 3.22)
project(ronny_fuzz LANGUAGES C CXX)

set(RONNY_SOURCE_ROOT "" CACHE PATH "The repository")
set(RONNY_GENERATED_DIR "" CACHE PATH "The main build's generated headers (version/ronny_version.h)")
set(RONNY_DATA_FROM_PROGRAM "" CACHE STRING "Where the data folder lies relative to the programs")
if(NOT RONNY_SOURCE_ROOT OR NOT RONNY_GENERATED_DIR)
  message(FATAL_ERROR "RONNY_SOURCE_ROOT and RONNY_GENERATED_DIR must be given")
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
set(app_dir ${RONNY_SOURCE_ROOT}/app)
set(firmware_dir ${RONNY_SOURCE_ROOT}/firmware)

# The source lists, as the libraries keep them.
foreach(folder protocol recording mission os link station cli)
  include(${app_dir}/${folder}/sources.cmake)
endforeach()
foreach(folder core/bus core/comm core/control core/calibration sim)
  include(${firmware_dir}/${folder}/sources.cmake)
endforeach()

# Each library is compiled once, instrumented for the fuzzer
# (fuzzer-no-link), into a static library that the targets share; a target
# takes only the objects it calls. Includes are by folder from app/
# ("protocol/ronny_protocol.h"), firmware/ ("core/bus/bus_queue.h",
# "sim/maze.hpp") and the generated headers, as in the main build.
# fuzz_library(NAME SOURCES... [LINKS libraries...])
function(fuzz_library name)
  cmake_parse_arguments(PARSE_ARGV 1 arg "" "" "LINKS")
  add_library(${name} STATIC ${arg_UNPARSED_ARGUMENTS})
  target_include_directories(${name} PUBLIC ${app_dir} ${firmware_dir} ${RONNY_GENERATED_DIR})
  target_compile_options(${name} PRIVATE -fsanitize=fuzzer-no-link,address,undefined ${fuzz_flags_common})
  target_link_libraries(${name} PUBLIC ${arg_LINKS})
endfunction()
fuzz_library(fuzz_protocol ${RONNY_PROTOCOL_C_SOURCES})
fuzz_library(fuzz_protocol_cpp ${RONNY_PROTOCOL_CPP_SOURCES} LINKS fuzz_protocol)
fuzz_library(fuzz_recording ${RONNY_RECORDING_SOURCES} LINKS fuzz_protocol_cpp)
fuzz_library(fuzz_mission_score ${RONNY_MISSION_SCORE_SOURCES})
fuzz_library(fuzz_mission ${RONNY_MISSION_SOURCES} LINKS fuzz_mission_score fuzz_recording)
fuzz_library(fuzz_os ${RONNY_OS_SOURCES})
set_source_files_properties(${RONNY_OS_PROGRAM_FOLDER_SOURCE} PROPERTIES COMPILE_DEFINITIONS
  "RONNY_DATA_FROM_PROGRAM=\"${RONNY_DATA_FROM_PROGRAM}\"")
fuzz_library(fuzz_sim_maze ${RONNY_SIM_MAZE_SOURCES})
fuzz_library(fuzz_sim_world ${RONNY_SIM_WORLD_SOURCES} LINKS fuzz_sim_maze fuzz_mission_score fuzz_protocol)
fuzz_library(fuzz_fw_bus ${RONNY_FW_BUS_SOURCES} LINKS fuzz_protocol)
fuzz_library(fuzz_fw_comm ${RONNY_FW_COMM_SOURCES} LINKS fuzz_fw_bus)
fuzz_library(fuzz_fw_calibration ${RONNY_FW_CALIBRATION_SOURCES} ${RONNY_FW_CALIBRATION_HOST_SOURCES} LINKS fuzz_fw_bus)
fuzz_library(fuzz_fw_control ${RONNY_FW_CONTROL_SOURCES} LINKS fuzz_fw_calibration fuzz_fw_bus)
# The parts of programs and Qt libraries the targets take (each list's
# sources.cmake says what it may call).
fuzz_library(fuzz_cli_text_forms ${RONNY_CLI_TEXT_FORM_SOURCES} LINKS fuzz_recording)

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
fuzz_target(encode ${tests_dir}/encode/encode_fuzz.cpp fuzz_cli_text_forms)
fuzz_target(timed_decoder ${tests_dir}/timed_decoder/timed_decoder_fuzz.cpp fuzz_recording)
fuzz_target(maze ${tests_dir}/maze/maze_fuzz.cpp fuzz_sim_maze)
fuzz_target(csv_export ${tests_dir}/csv_export/csv_export_fuzz.cpp fuzz_cli_text_forms)
# The firmware cores, from the lists their AVR images use: the comm unit's
# frame reader feeding the control unit.
fuzz_target(pc_frames ${tests_dir}/pc_frames/pc_frames_fuzz.cpp fuzz_fw_comm fuzz_fw_control)
fuzz_target(bus_ring ${tests_dir}/bus_ring/bus_ring_fuzz.cpp fuzz_fw_bus)
fuzz_target(comm_relay ${tests_dir}/comm_relay/comm_relay_fuzz.cpp fuzz_fw_comm)

# The emulator (firmware/emu), when the main build has it (simavr found):
# its image loader, ronny-emu's command line, and the communication unit's
# USART behind the PC's serial line on a chip of simavr's core (linked as
# the system has it, uninstrumented, as the emulator links it). The include
# folders are those the main build compiles ronny-emu with.
option(RONNY_FUZZ_EMU "Build the emulator's targets (the main build has ronny-emu)" OFF)
set(RONNY_EMU_INCLUDE_DIRS "" CACHE STRING "The include folders of ronny-emu ('|'-separated)")
if(RONNY_FUZZ_EMU)
  include(${firmware_dir}/emu/sources.cmake)
  find_package(PkgConfig REQUIRED)
  pkg_check_modules(SIMAVR REQUIRED IMPORTED_TARGET simavr)
  string(REPLACE "|" ";" emu_includes "${RONNY_EMU_INCLUDE_DIRS}")
  fuzz_library(fuzz_emu_bus ${RONNY_EMU_BUS_SOURCES})
  fuzz_library(fuzz_emu ${RONNY_EMU_SOURCES} LINKS fuzz_emu_bus fuzz_sim_world PkgConfig::SIMAVR)
  target_include_directories(fuzz_emu SYSTEM PRIVATE ${SIMAVR_INCLUDE_DIRS})
  target_include_directories(fuzz_emu PUBLIC ${emu_includes})
  fuzz_target(elf_image ${tests_dir}/elf_image/elf_image_fuzz.cpp fuzz_emu)
  # The seeds' writer is a plain program (elf_image_seeds.cpp).
  add_executable(elf_image_seeds ${tests_dir}/elf_image/elf_image_seeds.cpp)
  target_compile_options(elf_image_seeds PRIVATE -Wall -Wextra $<$<BOOL:${RONNY_WERROR}>:-Werror>)

  fuzz_library(fuzz_emu_arguments ${RONNY_EMU_ARGUMENTS_SOURCES} LINKS fuzz_os fuzz_sim_world)
  target_include_directories(fuzz_emu_arguments PUBLIC ${emu_includes})
  fuzz_target(emu_arguments ${tests_dir}/emu_arguments/emu_arguments_fuzz.cpp fuzz_emu_arguments)

  fuzz_target(emu_usart ${tests_dir}/emu_usart/emu_usart_fuzz.cpp fuzz_emu)
  target_sources(emu_usart_fuzz PRIVATE ${RONNY_EMU_LEAK_SUPPRESSION_SOURCES})
endif()

# The station's parts without a window: a replay's reading of a file
# (app/link's ReplayCursor, ReplayTimeline, ReplayMarks with app/mission's
# tracker) and ronny-station's command line.
# Qt itself is linked as the system has it, uninstrumented.
find_package(Qt6 REQUIRED COMPONENTS Core)
fuzz_library(fuzz_link_replay_reading ${RONNY_LINK_REPLAY_READING_SOURCES} LINKS fuzz_mission Qt6::Core)
fuzz_target(replay ${tests_dir}/replay/replay_fuzz.cpp fuzz_link_replay_reading)
fuzz_library(fuzz_station_command_line ${RONNY_STATION_COMMAND_LINE_SOURCES} LINKS Qt6::Core)
fuzz_target(station_arguments ${tests_dir}/station_arguments/station_arguments_fuzz.cpp fuzz_station_command_line)
