# Session recordings: the file format, its writer and reader (no Qt), and the
# decoding of a recording's two byte streams with times.
# See docs/recording-format.md.
ronny_app_library(recording
    crc32.cpp
    record.cpp
    wall_clock.cpp
    session_header.cpp
    record_encoding.cpp
    parser.cpp
    reader.cpp
    record_stream.cpp
    session_summary.cpp
    writer.cpp
    coalescing_writer.cpp
    play_clock.cpp
    sniff.cpp
    timed_decoder.cpp
    event_file.cpp
    side_files.cpp
    timed_event_json.cpp)
target_link_libraries(ronny_recording PUBLIC ronny::protocol_cpp PRIVATE ronny::version)
set_target_properties(ronny_recording PROPERTIES POSITION_INDEPENDENT_CODE ON)

# The sources that need nothing but the C++ standard library and POSIX: the
# libFuzzer project (tests/fuzz) compiles these with clang.
set(RONNY_RECORDING_FORMAT_SOURCES
    ${CMAKE_CURRENT_SOURCE_DIR}/crc32.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/record.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/wall_clock.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/session_header.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/record_encoding.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/parser.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/reader.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/record_stream.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/session_summary.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/sniff.cpp
    CACHE INTERNAL "Recording format sources without dependencies")
