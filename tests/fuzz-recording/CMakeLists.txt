# A libFuzzer target for the recording reader. A standalone project, built
# with clang by tests/recording through ExternalProject (see
# RonnyRecordingFuzz.cmake), because libFuzzer needs clang while the main
# build may use gcc.
cmake_minimum_required(VERSION 3.22)
project(ronny_recording_fuzz LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)

if(NOT RONNY_RECORDING_DIR OR NOT RONNY_RECORDING_FORMAT_SOURCES)
  message(FATAL_ERROR "pass -DRONNY_RECORDING_DIR=... and -DRONNY_RECORDING_FORMAT_SOURCES=...")
endif()

option(RONNY_WERROR "Treat compiler warnings as errors" OFF)
add_executable(fuzz_recording_reader fuzz_reader.cpp ${RONNY_RECORDING_FORMAT_SOURCES})
target_include_directories(fuzz_recording_reader PRIVATE ${RONNY_RECORDING_DIR}/..)
target_compile_options(fuzz_recording_reader PRIVATE -g -O1 -Wall -Wextra
  $<$<BOOL:${RONNY_WERROR}>:-Werror>
  -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined)
target_link_options(fuzz_recording_reader PRIVATE -fsanitize=fuzzer,address,undefined)
