# The link library's sources, listed once for this folder's library
# (CMakeLists.txt here) and the fuzz targets (tests/fuzz/project).
#
# The reading of a replay's file (cursor, timeline scan, seek-bar marks),
# which needs QtCore, the recording and the mission libraries alone: the fuzz
# targets compile this list, so a file these call goes in it (or in a
# library's list).
set(RONNY_LINK_REPLAY_READING_SOURCES
    ${CMAKE_CURRENT_LIST_DIR}/replay_cursor.hpp
    ${CMAKE_CURRENT_LIST_DIR}/replay_cursor.cpp
    ${CMAKE_CURRENT_LIST_DIR}/replay_marks.hpp
    ${CMAKE_CURRENT_LIST_DIR}/replay_marks.cpp
    ${CMAKE_CURRENT_LIST_DIR}/replay_timeline.hpp
    ${CMAKE_CURRENT_LIST_DIR}/replay_timeline.cpp)
# The whole library: the links, their threads, recording and port watching.
set(RONNY_LINK_SOURCES ${RONNY_LINK_REPLAY_READING_SOURCES}
    ${CMAKE_CURRENT_LIST_DIR}/monotonic_clock.hpp
    ${CMAKE_CURRENT_LIST_DIR}/link_state.hpp
    ${CMAKE_CURRENT_LIST_DIR}/link_state.cpp
    ${CMAKE_CURRENT_LIST_DIR}/decoded_batch.hpp
    ${CMAKE_CURRENT_LIST_DIR}/decoded_batch.cpp
    ${CMAKE_CURRENT_LIST_DIR}/link.hpp
    ${CMAKE_CURRENT_LIST_DIR}/link.cpp
    ${CMAKE_CURRENT_LIST_DIR}/link_worker.hpp
    ${CMAKE_CURRENT_LIST_DIR}/link_worker.cpp
    ${CMAKE_CURRENT_LIST_DIR}/pending_events.hpp
    ${CMAKE_CURRENT_LIST_DIR}/pending_events.cpp
    ${CMAKE_CURRENT_LIST_DIR}/session_folder.hpp
    ${CMAKE_CURRENT_LIST_DIR}/session_folder.cpp
    ${CMAKE_CURRENT_LIST_DIR}/threaded_link.hpp
    ${CMAKE_CURRENT_LIST_DIR}/threaded_link.cpp
    ${CMAKE_CURRENT_LIST_DIR}/reconnect_backoff.hpp
    ${CMAKE_CURRENT_LIST_DIR}/reconnect_backoff.cpp
    ${CMAKE_CURRENT_LIST_DIR}/serial_error_advice.hpp
    ${CMAKE_CURRENT_LIST_DIR}/serial_error_advice.cpp
    ${CMAKE_CURRENT_LIST_DIR}/serial_worker.hpp
    ${CMAKE_CURRENT_LIST_DIR}/serial_worker.cpp
    ${CMAKE_CURRENT_LIST_DIR}/port_path.hpp
    ${CMAKE_CURRENT_LIST_DIR}/port_path.cpp
    ${CMAKE_CURRENT_LIST_DIR}/serial_link.hpp
    ${CMAKE_CURRENT_LIST_DIR}/serial_link.cpp
    ${CMAKE_CURRENT_LIST_DIR}/sim_worker.hpp
    ${CMAKE_CURRENT_LIST_DIR}/sim_worker.cpp
    ${CMAKE_CURRENT_LIST_DIR}/sim_link.hpp
    ${CMAKE_CURRENT_LIST_DIR}/sim_link.cpp
    ${CMAKE_CURRENT_LIST_DIR}/replay_scan.hpp
    ${CMAKE_CURRENT_LIST_DIR}/replay_scan.cpp
    ${CMAKE_CURRENT_LIST_DIR}/replay_link.hpp
    ${CMAKE_CURRENT_LIST_DIR}/replay_link.cpp
    ${CMAKE_CURRENT_LIST_DIR}/session_recorder.hpp
    ${CMAKE_CURRENT_LIST_DIR}/session_recorder.cpp
    ${CMAKE_CURRENT_LIST_DIR}/port_watcher.hpp
    ${CMAKE_CURRENT_LIST_DIR}/port_watcher.cpp)
