# Tests that run the real `ronny` binary (decode and encode).
if(NOT TARGET ronny)
  message(WARNING "tests/cli: target ronny is not defined; CLI tests skipped")
  return()
endif()

set(RONNY_CLI_WORK_DIR ${CMAKE_CURRENT_BINARY_DIR}/work)
file(MAKE_DIRECTORY ${RONNY_CLI_WORK_DIR})

add_executable(cli_tests cli_test.cpp sample_test.cpp process_runner.cpp)
# ronny_protocol_cpp brings the C library (to build input streams) and nlohmann json.
target_link_libraries(cli_tests PRIVATE ronny_protocol_cpp GTest::gtest_main)
target_compile_definitions(cli_tests PRIVATE
  RONNY_CLI_PATH="$<TARGET_FILE:ronny>"
  RONNY_CLI_WORK_DIR="${RONNY_CLI_WORK_DIR}"
  RONNY_SAMPLES_DIR="${PROJECT_SOURCE_DIR}/resources/samples")
ronny_warnings(cli_tests)
# The tests run the binary: build it whenever the tests are built.
add_dependencies(cli_tests ronny)
gtest_discover_tests(cli_tests TEST_PREFIX "cli." DISCOVERY_TIMEOUT 60)
