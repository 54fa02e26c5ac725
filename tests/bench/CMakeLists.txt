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
target_link_libraries(sim_bench PRIVATE ronny::sim)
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
  target_link_libraries(station_bench PRIVATE ronny_station_window_support)
  target_compile_definitions(station_bench PRIVATE
    RONNY_CLI_PATH="$<TARGET_FILE:ronny>"
    RONNY_BENCH_MAZE="${PROJECT_SOURCE_DIR}/resources/mazes/09-goal-far.txt")
  add_dependencies(station_bench ronny)
  ronny_warnings(station_bench)
endif()
