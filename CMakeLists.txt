cmake_minimum_required(VERSION 3.22)

# The one version number of the project: --version of both programs, the
# About dialog and the packages all read it from here.
project(ronny VERSION 0.1.0
        DESCRIPTION "Ronny rescue robot: ground station, protocol, firmware and simulator"
        LANGUAGES C CXX)

set(CMAKE_C_STANDARD 99)
set(CMAKE_C_STANDARD_REQUIRED ON)
set(CMAKE_C_EXTENSIONS OFF)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(RONNY_BUILD_STATION "Build the Qt 6 ground station" ON)
option(RONNY_BUILD_TESTS "Build the test suites" ON)
option(RONNY_BUILD_AVR "Build the three ATmega1284P images with avr-gcc" ON)
option(RONNY_BUILD_FUZZ "Build the libFuzzer targets with clang" ON)
option(RONNY_BUILD_BENCHMARKS "Build the benchmarks" ON)
option(RONNY_SANITIZE "Build with address and undefined-behaviour sanitizers" OFF)
option(RONNY_WERROR "Treat compiler warnings as errors (on in the debug/CI preset)" OFF)

include(cmake/RonnyWarnings.cmake)
if(RONNY_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer
                      -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

include(GNUInstallDirs)

if(RONNY_BUILD_TESTS)
  enable_testing()
endif()

# Source folders; each one is a concept of the architecture (docs/architecture.md).
foreach(dir app/protocol firmware app/recording app/cli app/station)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()

if(RONNY_BUILD_TESTS)
  add_subdirectory(tests)
endif()

if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/packaging/CMakeLists.txt)
  add_subdirectory(packaging)
endif()
