# Tests of app/link: serial links over real pseudo-terminals, the port
# watcher, reconnection and a flood of bytes, with no models and no widgets
# (what a link does for the Session is tested in tests/session).
ronny_station_tests(link SERIAL
  PARALLEL_SUITES SerialErrorAdvice SerialErrorCause ReconnectBackoff PendingEvents SerialLink
  SOURCES
    serial_link_test.cpp
    serial_error_advice_test.cpp
    reconnect_backoff_test.cpp
    port_watcher_test.cpp
    flood_test.cpp
  LIBRARIES ronny::link)
target_compile_definitions(link_tests PRIVATE RONNY_DOCS_DIR="${PROJECT_SOURCE_DIR}/docs")
