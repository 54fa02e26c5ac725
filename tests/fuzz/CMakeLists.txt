# The libFuzzer targets, one folder each (decoder: the protocol's streaming
# decoder; recording: the session file reader). libFuzzer needs clang while
# the main build may use gcc, so they are built by a small standalone clang
# project (tests/fuzz/project) through ExternalProject, from the very
# sources of the libraries (the lists in each folder's sources.cmake). Each
# runs as a ctest test for a fixed time on its seed corpus and fails on any
# finding.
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
# The emulator's targets, when the emulator is built: its folder and the
# include folders ronny-emu is compiled with.
set(fuzz_emu_args -DRONNY_FUZZ_EMU=OFF)
set(fuzz_emu_products)
if(TARGET ronny-emu)
  set(fuzz_emu_args -DRONNY_FUZZ_EMU=ON
      "-DRONNY_EMU_INCLUDE_DIRS=$<JOIN:$<TARGET_PROPERTY:ronny-emu,INCLUDE_DIRECTORIES>,|>")
  set(fuzz_emu_products ${fuzz_build}/elf_image_fuzz ${fuzz_build}/elf_image_seeds ${fuzz_build}/emu_arguments_fuzz
      ${fuzz_build}/emu_usart_fuzz)
endif()
ExternalProject_Add(ronny_fuzz_targets
  SOURCE_DIR ${CMAKE_CURRENT_SOURCE_DIR}/project
  BINARY_DIR ${fuzz_build}
  LIST_SEPARATOR |
  CMAKE_ARGS -DCMAKE_C_COMPILER=${RONNY_FUZZ_CLANG}
             -DCMAKE_CXX_COMPILER=${RONNY_FUZZ_CLANGXX}
             -DCMAKE_BUILD_TYPE=Debug
             -DRONNY_WERROR=${RONNY_WERROR}
             -DRONNY_SOURCE_ROOT=${PROJECT_SOURCE_DIR}
             -DRONNY_DATA_FROM_PROGRAM=${RONNY_DATA_FROM_PROGRAM}
             -DCMAKE_C_COMPILER_LAUNCHER=${CMAKE_C_COMPILER_LAUNCHER}
             -DCMAKE_CXX_COMPILER_LAUNCHER=${CMAKE_CXX_COMPILER_LAUNCHER}
             -DRONNY_GENERATED_DIR=${PROJECT_BINARY_DIR}/generated
             ${fuzz_emu_args}
  BUILD_ALWAYS ON
  INSTALL_COMMAND ""
  BUILD_BYPRODUCTS ${fuzz_build}/decoder_fuzz ${fuzz_build}/recording_fuzz ${fuzz_build}/session_files_fuzz
                   ${fuzz_build}/replay_fuzz ${fuzz_build}/station_arguments_fuzz
                   ${fuzz_build}/encode_fuzz
                   ${fuzz_build}/timed_decoder_fuzz ${fuzz_build}/maze_fuzz
                   ${fuzz_build}/csv_export_fuzz ${fuzz_build}/pc_frames_fuzz ${fuzz_build}/bus_ring_fuzz
                   ${fuzz_build}/comm_relay_fuzz ${fuzz_emu_products})

# libFuzzer adds new inputs to the first corpus folder: a writable one in the
# build tree; the committed seeds are only read.
set(fuzz_work ${CMAKE_CURRENT_BINARY_DIR}/work)
foreach(target decoder recording session_files replay station_arguments encode timed_decoder maze csv_export pc_frames bus_ring comm_relay
               elf_image emu_arguments emu_usart)
  file(MAKE_DIRECTORY ${fuzz_work}/${target}/corpus ${fuzz_work}/${target}/artifacts)
endforeach()
file(MAKE_DIRECTORY ${fuzz_work}/elf_image/seeds)
# How long each fuzz test runs. The test command's runs are a regression
# check of every target on its corpus (which grows in the build tree from run
# to run) and a short search; a search for new faults wants minutes or hours
# per target: -DRONNY_FUZZ_SECONDS=600, or the target by hand
# (docs/architecture.md, "Tests"). 10 s: from a fresh clone's seeds, 12 of
# the 15 targets reach within 1.2 % of the edges 20 s reach; the three LONG
# ones (session_files, encode, emu_arguments) still found new edges after
# 10 s and run twice as long.
set(RONNY_FUZZ_SECONDS 10 CACHE STRING "Seconds each fuzz.* test runs its target (LONG ones twice that)")
# ronny_fuzz_test(NAME MAX_LEN [LONG] SEED_FOLDERS...): fuzz.NAME runs
# NAME_fuzz for RONNY_FUZZ_SECONDS (LONG: twice) on its writable corpus and
# the given seed folders; -timeout is the time budget per input (a slow input
# is a finding).
function(ronny_fuzz_test name max_len)
  cmake_parse_arguments(PARSE_ARGV 2 arg "LONG" "" "")
  set(seconds ${RONNY_FUZZ_SECONDS})
  if(arg_LONG)
    math(EXPR seconds "2 * ${RONNY_FUZZ_SECONDS}")
  endif()
  add_test(NAME fuzz.${name}
    COMMAND ${fuzz_build}/${name}_fuzz -max_total_time=${seconds} -timeout=2 -max_len=${max_len} -rss_limit_mb=2048
            -print_final_stats=1 -artifact_prefix=${fuzz_work}/${name}/artifacts/
            ${fuzz_work}/${name}/corpus ${arg_UNPARSED_ARGUMENTS})
  math(EXPR timeout "${seconds} + 90")
  set_tests_properties(fuzz.${name} PROPERTIES TIMEOUT ${timeout} LABELS fuzz)
endfunction()

ronny_fuzz_test(decoder 4096 ${CMAKE_CURRENT_SOURCE_DIR}/decoder/corpus)
# Each size limit reaches past the limit the target tests: a header text of
# 64 KB (twice, as version 2 stores it), a JSON line of 4 KB, a maze of 16 KB.
# The bundled sample recordings are the reader's seeds, with its findings
# (recording/corpus: header texts whose start_time is no time).
ronny_fuzz_test(recording 140000 ${CMAKE_CURRENT_SOURCE_DIR}/recording/corpus ${PROJECT_SOURCE_DIR}/resources/recordings)
# The readers of files on disk: a growing file polled piece by piece, and the
# session list's summary of a file's head and end (same seeds).
ronny_fuzz_test(session_files 140000 LONG ${PROJECT_SOURCE_DIR}/resources/recordings)
# The station's replay of a file: cursor, timeline scan and seek-bar marks
# (same seeds); ronny-station's command line (seeds: argument lists, NUL
# between arguments).
ronny_fuzz_test(replay 140000 ${PROJECT_SOURCE_DIR}/resources/recordings)
ronny_fuzz_test(station_arguments 4096 ${CMAKE_CURRENT_SOURCE_DIR}/station_arguments/corpus)
# The JSON lines of `ronny encode` (seeds: lines of `ronny decode`).
ronny_fuzz_test(encode 4500 LONG ${CMAKE_CURRENT_SOURCE_DIR}/encode/corpus)
ronny_fuzz_test(timed_decoder 4096)
# The bundled mazes are the maze reader's seeds.
ronny_fuzz_test(maze 17000 ${PROJECT_SOURCE_DIR}/resources/mazes)
# `ronny export --csv` on any file (seeds: the bundled recordings).
ronny_fuzz_test(csv_export 8192 ${PROJECT_SOURCE_DIR}/resources/recordings)
# The firmware: the PC's bytes into the comm unit's frame reader and on to
# the control unit; the bus queue and the byte ring against a model; the comm
# unit's relay between the bus and the PC.
ronny_fuzz_test(pc_frames 1024)
ronny_fuzz_test(bus_ring 1024)
ronny_fuzz_test(comm_relay 2048)

# The emulator: the image loader on the project's images and on variants
# with header fields at every boundary (written by fuzz.elf_image_seeds;
# the limit is past kMaxImageBytes, 8 MiB); ronny-emu's command line;
# the communication unit's USART fed by the PC's serial line (the limit is
# past the line's 64-byte backlog).
if(TARGET ronny-emu)
  set(fuzz_images ${PROJECT_BINARY_DIR}/firmware/avr)
  add_test(NAME fuzz.elf_image_seeds
           COMMAND ${fuzz_build}/elf_image_seeds ${fuzz_work}/elf_image/seeds ${fuzz_images}/ronny_comm.elf
                   ${fuzz_images}/ronny_control.elf ${fuzz_images}/ronny_sensor.elf)
  set_tests_properties(fuzz.elf_image_seeds PROPERTIES FIXTURES_SETUP fuzz_elf_image_seeds LABELS fuzz)
  ronny_fuzz_test(elf_image 8388672 ${fuzz_work}/elf_image/seeds)
  set_tests_properties(fuzz.elf_image PROPERTIES FIXTURES_REQUIRED fuzz_elf_image_seeds)
  ronny_fuzz_test(emu_arguments 4096 LONG ${CMAKE_CURRENT_SOURCE_DIR}/emu_arguments/corpus)
  ronny_fuzz_test(emu_usart 256 ${CMAKE_CURRENT_SOURCE_DIR}/emu_usart/corpus ${CMAKE_CURRENT_SOURCE_DIR}/decoder/corpus)
  set_tests_properties(fuzz.emu_usart PROPERTIES ENVIRONMENT RONNY_FUZZ_COMM_IMAGE=${fuzz_images}/ronny_comm.elf)
endif()
