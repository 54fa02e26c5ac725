# The libFuzzer targets, one folder each (decoder: the protocol's streaming
# decoder; recording: the session file reader). libFuzzer needs clang while
# the main build may use gcc, so they are built by a small standalone clang
# project (tests/fuzz/project) through ExternalProject, from the very
# sources of the libraries. Each runs as a ctest test for a fixed time on its
# seed corpus and fails on any finding.
if(NOT RONNY_BUILD_FUZZ)
  return()
endif()
find_program(RONNY_FUZZ_CLANG NAMES clang clang-14)
find_program(RONNY_FUZZ_CLANGXX NAMES clang++ clang++-14)
if(NOT RONNY_FUZZ_CLANG OR NOT RONNY_FUZZ_CLANGXX)
  message(FATAL_ERROR "clang not found (Debian: clang): it builds the fuzz targets; "
                      "configure with -DRONNY_BUILD_FUZZ=OFF to build without them")
endif()

include(ExternalProject)
set(fuzz_build ${CMAKE_CURRENT_BINARY_DIR}/clang-build)
# A list inside CMAKE_ARGS needs a separator other than ';'.
string(REPLACE ";" "|" protocol_sources "${RONNY_PROTOCOL_C_SOURCES}")
string(REPLACE ";" "|" recording_sources "${RONNY_RECORDING_FORMAT_SOURCES}")
ExternalProject_Add(ronny_fuzz_targets
  SOURCE_DIR ${CMAKE_CURRENT_SOURCE_DIR}/project
  BINARY_DIR ${fuzz_build}
  LIST_SEPARATOR |
  CMAKE_ARGS -DCMAKE_C_COMPILER=${RONNY_FUZZ_CLANG}
             -DCMAKE_CXX_COMPILER=${RONNY_FUZZ_CLANGXX}
             -DCMAKE_BUILD_TYPE=Debug
             -DRONNY_WERROR=${RONNY_WERROR}
             -DRONNY_APP_DIR=${PROJECT_SOURCE_DIR}/app
             -DRONNY_PROTOCOL_SOURCES=${protocol_sources}
             -DRONNY_RECORDING_SOURCES=${recording_sources}
  BUILD_ALWAYS ON
  INSTALL_COMMAND ""
  BUILD_BYPRODUCTS ${fuzz_build}/decoder_fuzz ${fuzz_build}/recording_fuzz)

# libFuzzer adds new inputs to the first corpus folder: a writable one in the
# build tree; the committed seeds are only read.
set(fuzz_work ${CMAKE_CURRENT_BINARY_DIR}/work)
file(MAKE_DIRECTORY ${fuzz_work}/decoder/corpus ${fuzz_work}/decoder/artifacts
                    ${fuzz_work}/recording/corpus ${fuzz_work}/recording/artifacts)
add_test(NAME fuzz.decoder
  COMMAND ${fuzz_build}/decoder_fuzz -max_total_time=30 -timeout=10 -rss_limit_mb=2048
          -print_final_stats=1 -artifact_prefix=${fuzz_work}/decoder/artifacts/
          ${fuzz_work}/decoder/corpus ${CMAKE_CURRENT_SOURCE_DIR}/decoder/corpus)
# The bundled sample recordings are the reader's seeds.
add_test(NAME fuzz.recording
  COMMAND ${fuzz_build}/recording_fuzz -max_total_time=20 -max_len=8192
          -print_final_stats=1 -artifact_prefix=${fuzz_work}/recording/artifacts/
          ${fuzz_work}/recording/corpus ${PROJECT_SOURCE_DIR}/resources/recordings)
set_tests_properties(fuzz.decoder fuzz.recording PROPERTIES TIMEOUT 120 LABELS fuzz)
