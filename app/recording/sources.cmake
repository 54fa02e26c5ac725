# The recording library's sources, listed once for this folder's library
# (CMakeLists.txt here) and the fuzz targets (tests/fuzz/project), which
# compile the whole list with clang: a new file is added here and reaches both.
set(RONNY_RECORDING_SOURCES
    ${CMAKE_CURRENT_LIST_DIR}/crc32.cpp
    ${CMAKE_CURRENT_LIST_DIR}/record.cpp
    ${CMAKE_CURRENT_LIST_DIR}/wall_clock.cpp
    ${CMAKE_CURRENT_LIST_DIR}/session_header.cpp
    ${CMAKE_CURRENT_LIST_DIR}/record_encoding.cpp
    ${CMAKE_CURRENT_LIST_DIR}/parser.cpp
    ${CMAKE_CURRENT_LIST_DIR}/reader.cpp
    ${CMAKE_CURRENT_LIST_DIR}/record_stream.cpp
    ${CMAKE_CURRENT_LIST_DIR}/session_summary.cpp
    ${CMAKE_CURRENT_LIST_DIR}/writer.cpp
    ${CMAKE_CURRENT_LIST_DIR}/coalescing_writer.cpp
    ${CMAKE_CURRENT_LIST_DIR}/play_clock.cpp
    ${CMAKE_CURRENT_LIST_DIR}/sniff.cpp
    ${CMAKE_CURRENT_LIST_DIR}/timed_decoder.cpp
    ${CMAKE_CURRENT_LIST_DIR}/event_file.cpp
    ${CMAKE_CURRENT_LIST_DIR}/side_files.cpp
    ${CMAKE_CURRENT_LIST_DIR}/timed_event_json.cpp)
