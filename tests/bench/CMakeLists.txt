# Benchmarks: they print figures and assert nothing (timing goals are read,
# not tested). Build them in a Release tree for real figures.
if(NOT RONNY_BUILD_BENCHMARKS)
  return()
endif()

# The decoder's throughput (Google Benchmark). The ctest test only runs it
# briefly, so it cannot rot.
find_package(benchmark REQUIRED)
add_executable(decoder_bench decoder_bench.cpp)
target_link_libraries(decoder_bench PRIVATE ronny::protocol benchmark::benchmark)
ronny_warnings(decoder_bench)
add_test(NAME bench.protocol_smoke
         COMMAND decoder_bench --benchmark_min_time=0.01 --benchmark_filter=-Past4GiB)
set_tests_properties(bench.protocol_smoke PROPERTIES TIMEOUT 120 LABELS bench)

# The simulator's speed (times real time) and the mission figures:
# `sim_bench resources/mazes` in a Release tree. The smoke test runs one
# maze and one generated mission; the bench fails when a mission does.
add_executable(sim_bench sim_bench.cpp)
target_link_libraries(sim_bench PRIVATE ronny::sim ronny_test_maze_files)
ronny_warnings(sim_bench)
add_test(NAME bench.sim_smoke COMMAND sim_bench ${PROJECT_SOURCE_DIR}/resources/mazes --smoke)
set_tests_properties(bench.sim_smoke PROPERTIES TIMEOUT 300 LABELS bench)

# Resynchronising after worst-case damage (1 MB must take under 0.5 s in a
# Release build). The ctest test runs the small sizes only.
add_executable(resync_bench resync_bench.cpp)
target_link_libraries(resync_bench PRIVATE ronny::recording)
ronny_warnings(resync_bench)
add_test(NAME bench.resync_smoke COMMAND resync_bench --quick)
set_tests_properties(bench.resync_smoke PROPERTIES TIMEOUT 120 LABELS bench)

# The station's speed figures: latency pty -> model, map paint, GUI-thread
# blocking under a flood, port poll, replay load and seek in a 30-minute
# session, sensor plot redraw, CPU during a live `ronny sim --pty` mission.
if(RONNY_BUILD_STATION)
  add_executable(station_bench station_bench.cpp replay_bench.cpp plot_bench.cpp)
  target_link_libraries(station_bench PRIVATE ronny_station_window_support ronny_station_load)
  target_compile_definitions(station_bench PRIVATE
    RONNY_CLI_PATH="$<TARGET_FILE:ronny>"
    RONNY_BENCH_MAZE="${PROJECT_SOURCE_DIR}/resources/mazes/09-goal-far.txt")
  add_dependencies(station_bench ronny)
  ronny_warnings(station_bench)
endif()

# The map's path at 10 k, 1 M and 10 M positions (its budget, the repaint's
# cost) and a position-heavy stream at ten times the link rate. Its test is
# the quick run (10 k and 100 k positions, 3 s of stream).
if(RONNY_BUILD_STATION)
  add_executable(map_path_bench map_path_bench.cpp)
  target_link_libraries(map_path_bench PRIVATE ronny_station_load ronny_station_window_support)
  ronny_warnings(map_path_bench)
  add_test(NAME bench.map_path_smoke COMMAND map_path_bench --quick)
  set_tests_properties(bench.map_path_smoke PROPERTIES TIMEOUT 300 LABELS bench
                       ENVIRONMENT "QT_QPA_PLATFORM=offscreen")
endif()

# A big replay (150 MB of the full link rate by default): how long opening
# blocks the GUI thread, when the length and marks are known, a backward seek.
if(RONNY_BUILD_STATION)
  add_executable(replay_open_bench replay_open_bench.cpp)
  target_link_libraries(replay_open_bench PRIVATE ronny_station_test_support)
  ronny_warnings(replay_open_bench)
endif()

# Endurance and flood figures of the whole window over a pty, recording on
# (the load: tests/bench/station_load.hpp). soak_bench: memory and CPU over
# an hour at ten times the link's byte rate; its test is a 2-minute run that
# fails when the memory grows after the warm-up (a behaviour: every budget is
# full by then, so growth means something unbounded). flood_bench (figures
# only): the GUI's longest gap and the memory under a flood, the recording's
# overhead on disk.
if(RONNY_BUILD_STATION)
  add_library(ronny_station_load STATIC station_load.hpp station_load.cpp)
  target_link_libraries(ronny_station_load PUBLIC ronny_station_test_support ronny::sim)
  ronny_warnings(ronny_station_load)
  # The maze of the benches' mission traffic.
  set(bench_maze_definition RONNY_BENCH_MAZE="${PROJECT_SOURCE_DIR}/resources/mazes/09-goal-far.txt")
  foreach(bench soak_bench flood_bench)
    add_executable(${bench} ${bench}.cpp)
    target_link_libraries(${bench} PRIVATE ronny_station_load ronny_station_window_support)
    target_compile_definitions(${bench} PRIVATE ${bench_maze_definition})
    ronny_warnings(${bench})
  endforeach()
  target_sources(flood_bench PRIVATE gui_task_timer.hpp gui_task_timer.cpp)
  # mission_tracker_bench (figures only): what the mission tracker keeps as
  # the soak's missions go by, apart from the rest of the station.
  add_executable(mission_tracker_bench mission_tracker_bench.cpp)
  target_link_libraries(mission_tracker_bench PRIVATE ronny_station_load ronny::mission ronny::recording)
  target_compile_definitions(mission_tracker_bench PRIVATE ${bench_maze_definition})
  ronny_warnings(mission_tracker_bench)
  # The sensor history is cut to 20 s so that every budget is full within
  # the 45 s warm-up. 16 MiB in the next 75 s is the bound: an unbounded
  # store grows far faster at this rate (before the budgets the station grew
  # 36 bytes per byte received: 300 MB here), while the debug build's
  # allocator alone creeps by about 4-5 MiB (the Release build stays flat:
  # docs/performance.md). The test command runs it in its release build
  # (release-check, CMakePresets.json), where it leaves most of a core to the
  # other tests; in a sanitizer build ASan keeps no quarantine here, so freed
  # memory is reused as in a normal build.
  add_test(NAME bench.soak_short
           COMMAND soak_bench --seconds 120 --warmup 45 --history-seconds 20 --max-growth-mib 16)
  set_tests_properties(bench.soak_short PROPERTIES TIMEOUT 300 LABELS bench
                       ENVIRONMENT "QT_QPA_PLATFORM=offscreen;ASAN_OPTIONS=quarantine_size_mb=0:thread_local_quarantine_size_kb=0:malloc_context_size=0")
endif()

# The emulator's speed per AVR instruction against simavr's bare
# avr_run_one loop, and its fast loop checked against the counting one
# (`emu_core_bench` in a Release tree). The smoke test fails when the two
# runs end in different states.
if(TARGET ronny_emu)
  find_package(PkgConfig REQUIRED)
  pkg_check_modules(RONNY_BENCH_SIMAVR REQUIRED IMPORTED_TARGET simavr)
  add_executable(emu_core_bench emu_core_bench.cpp)
  target_link_libraries(emu_core_bench PRIVATE ronny_emu ronny_emu_leak_suppressions PkgConfig::RONNY_BENCH_SIMAVR)
  target_compile_definitions(emu_core_bench PRIVATE
    RONNY_BENCH_IMAGE_DIR="${PROJECT_BINARY_DIR}/firmware/avr"
    RONNY_BENCH_MAZE_DIR="${PROJECT_SOURCE_DIR}/resources/mazes")
  add_dependencies(emu_core_bench ronny_avr_images)
  ronny_warnings(emu_core_bench)
  add_test(NAME bench.emu_core_smoke COMMAND emu_core_bench --seconds 0.8 --rounds 1)
  set_tests_properties(bench.emu_core_smoke PROPERTIES TIMEOUT 300 LABELS bench)
endif()
