# The decoder's libFuzzer target, built with clang in a small standalone
# project (tests/fuzz/project) because the main build may use gcc. The ctest
# test fuzz.decoder runs it for about 30 s on the committed seed corpus
# (tests/fuzz/corpus) and fails on any finding.
if(NOT RONNY_BUILD_FUZZ)
  return()
endif()
if(NOT RONNY_PROTOCOL_C_SOURCES)
  message(WARNING "tests/fuzz: RONNY_PROTOCOL_C_SOURCES is not set; fuzz target skipped")
  return()
endif()
find_program(RONNY_FUZZ_CLANG NAMES clang clang-14)
find_program(RONNY_FUZZ_CLANGXX NAMES clang++ clang++-14)
if(NOT RONNY_FUZZ_CLANG OR NOT RONNY_FUZZ_CLANGXX)
  message(WARNING "tests/fuzz: clang not found; fuzz target skipped")
  return()
endif()

include(ExternalProject)
set(fuzz_build ${CMAKE_CURRENT_BINARY_DIR}/clang-build)
# A list inside CMAKE_ARGS needs a separator other than ';'.
string(REPLACE ";" "|" protocol_sources "${RONNY_PROTOCOL_C_SOURCES}")
ExternalProject_Add(ronny_fuzz_targets
  SOURCE_DIR ${CMAKE_CURRENT_SOURCE_DIR}/project
  BINARY_DIR ${fuzz_build}
  LIST_SEPARATOR |
  CMAKE_ARGS -DCMAKE_C_COMPILER=${RONNY_FUZZ_CLANG}
             -DCMAKE_CXX_COMPILER=${RONNY_FUZZ_CLANGXX}
             -DCMAKE_BUILD_TYPE=Debug
             -DRONNY_WERROR=${RONNY_WERROR}
             -DRONNY_PROTOCOL_SOURCES=${protocol_sources}
             -DRONNY_PROTOCOL_INCLUDE=${PROJECT_SOURCE_DIR}/app
  BUILD_ALWAYS ON
  INSTALL_COMMAND ""
  BUILD_BYPRODUCTS ${fuzz_build}/fuzz_decoder)

# libFuzzer adds new inputs to the first corpus folder: a writable one in the
# build tree; the committed seeds are only read.
set(fuzz_work ${CMAKE_CURRENT_BINARY_DIR}/work)
file(MAKE_DIRECTORY ${fuzz_work}/corpus ${fuzz_work}/artifacts)
add_test(NAME fuzz.decoder
  COMMAND ${fuzz_build}/fuzz_decoder -max_total_time=30 -timeout=10 -rss_limit_mb=2048
          -print_final_stats=1 -artifact_prefix=${fuzz_work}/artifacts/
          ${fuzz_work}/corpus ${CMAKE_CURRENT_SOURCE_DIR}/corpus)
set_tests_properties(fuzz.decoder PROPERTIES TIMEOUT 120 LABELS fuzz)
