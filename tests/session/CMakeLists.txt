# Tests of app/session: the Session over real pseudo-terminals and replays of
# recordings, seen in its models: replays (seek, step, pause, damage, a big
# file in bounded memory), the link's health across losses and new
# sessions, and the recording of what crosses a live link.
ronny_station_tests(session SERIAL
  PARALLEL_SUITES LargeReplay ReplayTimes SessionsOverPty
  SOURCES
    replay_test.cpp
    large_replay_test.cpp
    session_recording_test.cpp
    link_health_test.cpp
  LIBRARIES ronny::session)
target_compile_definitions(session_tests PRIVATE RONNY_TEST_VERSION="${PROJECT_VERSION}")
