# Tests of the session recordings (app/recording) and of the `ronny`
# commands that read them (decode, export, replay).
if(NOT TARGET ronny_recording)
  message(WARNING "tests/recording: ronny_recording is not defined; recording tests skipped")
  return()
endif()

# The scripted sample session; also the source of the bundled sample file.
add_library(recording_sample_session STATIC sample_session.cpp)
target_include_directories(recording_sample_session PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(recording_sample_session PUBLIC ronny_recording ronny_protocol)
ronny_warnings(recording_sample_session)

add_executable(make_sample_recording make_sample_recording.cpp)
target_link_libraries(make_sample_recording PRIVATE recording_sample_session)
ronny_warnings(make_sample_recording)

# Rewrites resources/recordings/sample-session.ronnyrec (run by hand after
# changing sample_session.cpp; the sample test says when it is stale).
set(RONNY_SAMPLE_RECORDING ${PROJECT_SOURCE_DIR}/resources/recordings/sample-session.ronnyrec)
add_custom_target(ronny_sample_recording
  COMMAND make_sample_recording ${RONNY_SAMPLE_RECORDING}
  COMMENT "Writing resources/recordings/sample-session.ronnyrec" VERBATIM)

add_executable(recording_tests
  test_support.cpp
  format_test.cpp
  damage_test.cpp
  growing_file_test.cpp
  crash_test.cpp
  timed_decoder_test.cpp
  sample_recording_test.cpp
  cli_test.cpp)
target_link_libraries(recording_tests PRIVATE recording_sample_session GTest::gtest_main)
target_compile_definitions(recording_tests PRIVATE
  RONNY_RECORDING_TEST_SCRATCH="${CMAKE_CURRENT_BINARY_DIR}/scratch"
  RONNY_SAMPLE_RECORDING="${RONNY_SAMPLE_RECORDING}"
  RONNY_CLI_PATH="$<TARGET_FILE:ronny>")
add_dependencies(recording_tests ronny)
ronny_warnings(recording_tests)
gtest_discover_tests(recording_tests TEST_PREFIX "recording." DISCOVERY_TIMEOUT 60)

# The reader under libFuzzer: a standalone clang project (tests/fuzz-recording).
if(RONNY_BUILD_FUZZ)
  include(${PROJECT_SOURCE_DIR}/tests/fuzz-recording/RonnyRecordingFuzz.cmake)
endif()
