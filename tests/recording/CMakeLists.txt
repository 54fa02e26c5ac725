# Tests of app/recording: the session file format, its writer and reader,
# damage, growing files, crashes, and decoding a recording with times. (The
# `ronny` commands that read recordings are tested in tests/cli; the reader's
# fuzz target is tests/fuzz/recording.)

# The scripted sample session (tests/support/sample_session.cpp) is the
# source of the bundled sample file.
add_executable(make_sample_recording make_sample_recording.cpp)
target_link_libraries(make_sample_recording PRIVATE ronny_recording_sample_session)
ronny_warnings(make_sample_recording)

# Rewrites resources/recordings/sample-session.ronnyrec (run by hand after
# changing tests/support/sample_session.cpp; the sample test says when it is stale).
set(RONNY_SAMPLE_RECORDING ${PROJECT_SOURCE_DIR}/resources/recordings/sample-session.ronnyrec)
add_custom_target(ronny_sample_recording
  COMMAND make_sample_recording ${RONNY_SAMPLE_RECORDING}
  COMMENT "Writing resources/recordings/sample-session.ronnyrec" VERBATIM)

add_executable(recording_tests
  format_test.cpp
  damage_test.cpp
  growing_file_test.cpp
  crash_test.cpp
  timed_decoder_test.cpp
  resync_test.cpp
  session_summary_test.cpp
  sample_recording_test.cpp)
target_link_libraries(recording_tests PRIVATE ronny_recording_test_files GTest::gtest_main)
target_compile_definitions(recording_tests PRIVATE RONNY_SAMPLE_RECORDING="${RONNY_SAMPLE_RECORDING}")
ronny_warnings(recording_tests)
ronny_discover_tests(recording_tests)
