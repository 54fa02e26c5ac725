# Google Benchmark of the decoder's throughput (`bench_protocol`). Not part of
# pass/fail: the ctest test only runs it briefly, so it cannot rot.
if(NOT RONNY_BUILD_BENCHMARKS)
  return()
endif()
find_package(benchmark QUIET)
if(NOT benchmark_FOUND)
  message(WARNING "tests/bench: Google Benchmark not found; bench_protocol skipped")
  return()
endif()

add_executable(bench_protocol bench_decoder.cpp)
target_link_libraries(bench_protocol PRIVATE ronny_protocol benchmark::benchmark)
ronny_warnings(bench_protocol)
add_test(NAME bench.protocol_smoke
         COMMAND bench_protocol --benchmark_min_time=0.01 --benchmark_filter=-Past4GiB)
set_tests_properties(bench.protocol_smoke PROPERTIES TIMEOUT 120 LABELS bench)
