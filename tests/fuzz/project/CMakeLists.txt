# Standalone project for the libFuzzer targets, configured by
# tests/fuzz/CMakeLists.txt with clang (the main build may use gcc, which has
# no libFuzzer). It compiles the protocol library's C sources directly.
cmake_minimum_required(VERSION 3.22)
project(ronny_fuzz LANGUAGES C CXX)

set(RONNY_PROTOCOL_SOURCES "" CACHE STRING "C sources of the protocol library")
set(RONNY_PROTOCOL_INCLUDE "" CACHE PATH "Include folder of the protocol library")
if(NOT RONNY_PROTOCOL_SOURCES OR NOT RONNY_PROTOCOL_INCLUDE)
  message(FATAL_ERROR "RONNY_PROTOCOL_SOURCES and RONNY_PROTOCOL_INCLUDE must be given")
endif()

option(RONNY_WERROR "Treat compiler warnings as errors" OFF)
set(fuzz_flags -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=all
               -fno-omit-frame-pointer -g -O1)

add_executable(fuzz_decoder ${CMAKE_CURRENT_SOURCE_DIR}/../fuzz_decoder.cpp
                            ${RONNY_PROTOCOL_SOURCES})
target_include_directories(fuzz_decoder PRIVATE ${RONNY_PROTOCOL_INCLUDE})
set_target_properties(fuzz_decoder PROPERTIES C_STANDARD 99 C_EXTENSIONS OFF
                                              CXX_STANDARD 17 CXX_EXTENSIONS OFF)
target_compile_options(fuzz_decoder PRIVATE ${fuzz_flags} -Wall -Wextra
                                            $<$<BOOL:${RONNY_WERROR}>:-Werror>
                                            $<$<COMPILE_LANGUAGE:C>:-pedantic>)
target_link_options(fuzz_decoder PRIVATE -fsanitize=fuzzer,address,undefined)
