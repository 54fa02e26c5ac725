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
set(fuzz_flags ${fuzz_sanitizers} -fno-sanitize-recover=all -fno-omit-frame-pointer -g -O1
               -Wall -Wextra $<$<BOOL:${RONNY_WERROR}>:-Werror> $<$<COMPILE_LANGUAGE:C>:-pedantic>)
set(tests_dir ${CMAKE_CURRENT_SOURCE_DIR}/..)

set(protocol_cpp_sources ${RONNY_APP_DIR}/protocol/ronny_message.cpp ${RONNY_APP_DIR}/protocol/ronny_message_json.cpp)
set(maze_dir ${RONNY_APP_DIR}/../firmware/sim)
add_executable(decoder_fuzz ${tests_dir}/decoder/decoder_fuzz.cpp ${RONNY_PROTOCOL_SOURCES})
add_executable(recording_fuzz ${tests_dir}/recording/recording_fuzz.cpp ${RONNY_RECORDING_SOURCES})
add_executable(encode_fuzz ${tests_dir}/encode/encode_fuzz.cpp ${RONNY_APP_DIR}/cli/json_line.cpp
               ${protocol_cpp_sources} ${RONNY_PROTOCOL_SOURCES})
add_executable(timed_decoder_fuzz ${tests_dir}/timed_decoder/timed_decoder_fuzz.cpp
               ${RONNY_APP_DIR}/recording/timed_decoder.cpp ${RONNY_APP_DIR}/recording/record.cpp
               ${protocol_cpp_sources} ${RONNY_PROTOCOL_SOURCES})
add_executable(maze_fuzz ${tests_dir}/maze/maze_fuzz.cpp ${maze_dir}/maze.cpp ${maze_dir}/maze_file.cpp
               ${maze_dir}/maze_check.cpp ${maze_dir}/maze_paths.cpp)
target_include_directories(maze_fuzz PRIVATE ${maze_dir})
add_executable(csv_export_fuzz ${tests_dir}/csv_export/csv_export_fuzz.cpp ${RONNY_APP_DIR}/cli/csv_rows.cpp
               ${RONNY_APP_DIR}/recording/timed_decoder.cpp ${RONNY_RECORDING_SOURCES}
               ${protocol_cpp_sources} ${RONNY_PROTOCOL_SOURCES})

# The firmware cores, from the lists their AVR images use.
set(firmware_dir ${RONNY_APP_DIR}/../firmware/core)
include(${firmware_dir}/bus/sources.cmake)
include(${firmware_dir}/comm/sources.cmake)
include(${firmware_dir}/control/sources.cmake)
add_executable(pc_frames_fuzz ${tests_dir}/pc_frames/pc_frames_fuzz.cpp ${firmware_dir}/comm/pc_frame_reader.c
               ${RONNY_FW_CONTROL_SOURCES} ${RONNY_FW_BUS_SOURCES} ${RONNY_PROTOCOL_SOURCES})
target_include_directories(pc_frames_fuzz PRIVATE ${RONNY_FW_COMM_INCLUDE_DIR} ${RONNY_FW_CONTROL_INCLUDE_DIR}
                                                  ${RONNY_FW_BUS_INCLUDE_DIR})
add_executable(bus_ring_fuzz ${tests_dir}/bus_ring/bus_ring_fuzz.cpp ${RONNY_FW_BUS_SOURCES} ${RONNY_PROTOCOL_SOURCES})
target_include_directories(bus_ring_fuzz PRIVATE ${RONNY_FW_BUS_INCLUDE_DIR})
add_executable(comm_relay_fuzz ${tests_dir}/comm_relay/comm_relay_fuzz.cpp ${RONNY_FW_COMM_SOURCES}
               ${RONNY_FW_BUS_SOURCES} ${RONNY_PROTOCOL_SOURCES})
target_include_directories(comm_relay_fuzz PRIVATE ${RONNY_FW_COMM_INCLUDE_DIR} ${RONNY_FW_BUS_INCLUDE_DIR})
foreach(target decoder_fuzz recording_fuzz encode_fuzz timed_decoder_fuzz maze_fuzz csv_export_fuzz
               pc_frames_fuzz bus_ring_fuzz comm_relay_fuzz)
  target_include_directories(${target} PRIVATE ${RONNY_APP_DIR} ${RONNY_APP_DIR}/protocol)
  target_compile_options(${target} PRIVATE ${fuzz_flags})
  target_link_options(${target} PRIVATE ${fuzz_sanitizers})
endforeach()
