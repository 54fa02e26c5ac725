# Builds tests/fuzz-recording with clang as an external project and runs the
# fuzzer for about 20 s as a ctest test (any crash, sanitizer report or
# broken invariant fails it). Included by tests/recording/CMakeLists.txt.
include(ExternalProject)
find_program(RONNY_FUZZ_CLANGXX NAMES clang++ clang++-14)
if(NOT RONNY_FUZZ_CLANGXX)
  message(WARNING "clang++ not found: the recording reader fuzz test is skipped")
  return()
endif()

set(fuzz_build ${CMAKE_CURRENT_BINARY_DIR}/fuzz-recording)
# ExternalProject passes lists with another separator.
string(REPLACE ";" "|" fuzz_sources "${RONNY_RECORDING_FORMAT_SOURCES}")
ExternalProject_Add(fuzz_recording_reader_build
  SOURCE_DIR ${PROJECT_SOURCE_DIR}/tests/fuzz-recording
  BINARY_DIR ${fuzz_build}
  LIST_SEPARATOR |
  CMAKE_ARGS -DCMAKE_CXX_COMPILER=${RONNY_FUZZ_CLANGXX}
             -DCMAKE_BUILD_TYPE=RelWithDebInfo
             -DRONNY_WERROR=${RONNY_WERROR}
             -DRONNY_RECORDING_DIR=${PROJECT_SOURCE_DIR}/app/recording
             -DRONNY_RECORDING_FORMAT_SOURCES=${fuzz_sources}
  BUILD_ALWAYS ON
  INSTALL_COMMAND ""
  BUILD_BYPRODUCTS ${fuzz_build}/fuzz_recording_reader)

# New inputs go to the first (build-tree) directory; the sample recordings
# are the seeds.
file(MAKE_DIRECTORY ${fuzz_build}/corpus)
add_test(NAME recording_fuzz_reader
  COMMAND ${fuzz_build}/fuzz_recording_reader -max_total_time=20 -max_len=8192
          -print_final_stats=1 -artifact_prefix=${fuzz_build}/
          ${fuzz_build}/corpus ${PROJECT_SOURCE_DIR}/resources/recordings)
set_tests_properties(recording_fuzz_reader PROPERTIES LABELS fuzz TIMEOUT 120)
