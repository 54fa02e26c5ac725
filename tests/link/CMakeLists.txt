# Tests of app/link: serial links over real pseudo-terminals, the port
# watcher, reconnection, replays and session recording through the Session,
# with no widgets.
ronny_station_tests(link SERIAL
  SOURCES
    serial_link_test.cpp
    serial_error_advice_test.cpp
    reconnect_backoff_test.cpp
    port_watcher_test.cpp
    replay_test.cpp
    large_replay_test.cpp
    session_recording_test.cpp
    flood_test.cpp
    link_health_test.cpp
  LIBRARIES ronny::link)
target_compile_definitions(link_tests PRIVATE
  RONNY_DOCS_DIR="${PROJECT_SOURCE_DIR}/docs"
  RONNY_TEST_VERSION="${PROJECT_VERSION}")
