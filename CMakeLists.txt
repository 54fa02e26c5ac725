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
# GPL-3 (it links simavr): a separate program, never linked by the rest.
option(RONNY_BUILD_EMU "Build ronny-emu, the AVR images on emulated chips (needs simavr)" OFF)
option(RONNY_SANITIZE "Build with address and undefined-behaviour sanitizers" OFF)
option(RONNY_WERROR "Treat compiler warnings as errors (on in the dev, debug and release-check presets)" OFF)

include(cmake/RonnyCompilerCache.cmake)
include(cmake/RonnyWarnings.cmake)
include(cmake/RonnyLibraries.cmake)
include(cmake/RonnyLinkTimeOptimisation.cmake)
include(cmake/RonnyArchitecture.cmake)
include(cmake/RonnySanitizers.cmake)

include(cmake/RonnyLayout.cmake)

if(RONNY_BUILD_TESTS)
  enable_testing()
endif()

# The one version number as a header ("version/ronny_version.h":
# RONNY_VERSION) for every program and library that shows or records it.
configure_file(cmake/ronny_version.h.in ${PROJECT_BINARY_DIR}/generated/version/ronny_version.h @ONLY)
add_library(ronny_version INTERFACE)
add_library(ronny::version ALIAS ronny_version)
target_include_directories(ronny_version INTERFACE ${PROJECT_BINARY_DIR}/generated)

# Each folder makes its own libraries and programs from its own sources;
# docs/architecture.md draws how they depend on each other, and
# cmake/RonnyArchitecture.cmake holds the links allowed. Code includes headers
# by folder: "recording/writer.hpp".
add_subdirectory(app/protocol)
add_subdirectory(app/recording)
add_subdirectory(app/mission)
add_subdirectory(app/os)
add_subdirectory(firmware)
add_subdirectory(app/pose)
add_subdirectory(app/runscore)
add_subdirectory(app/bringup)
# Qt's Gui (QPainter, QImage, QPdfWriter; no widgets, no display) for the
# report page, which `ronny report --png/--pdf` draws too: found whether or
# not the station is built.
find_package(Qt6 6.2 REQUIRED COMPONENTS Core Gui)
add_subdirectory(app/report_page)
add_subdirectory(app/cli)
if(RONNY_BUILD_STATION)
  find_package(Qt6 6.2 REQUIRED COMPONENTS Core Gui Widgets SerialPort)
  add_subdirectory(app/model)
  add_subdirectory(app/link)
  add_subdirectory(app/session)
  add_subdirectory(app/gamepad)
  add_subdirectory(app/teleop)
  add_subdirectory(app/widgets)
  add_subdirectory(app/station)
endif()

if(RONNY_BUILD_TESTS)
  add_subdirectory(tests)
endif()

add_subdirectory(packaging)

# Every library links what cmake/RonnyArchitecture.cmake (and the table of
# docs/architecture.md) allows it, and nothing else.
ronny_check_architecture()
