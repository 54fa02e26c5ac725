# The mission library's sources, listed once for this folder's libraries
# (CMakeLists.txt here) and the fuzz targets (tests/fuzz/project), which
# compile the whole lists with clang: a new file is added here and reaches both.
#
# ronny::mission_score: the competition's score alone.
set(RONNY_MISSION_SCORE_SOURCES
    ${CMAKE_CURRENT_LIST_DIR}/score.hpp
    ${CMAKE_CURRENT_LIST_DIR}/score.cpp)
# ronny::mission: the mission as the station follows it.
set(RONNY_MISSION_SOURCES
    ${CMAKE_CURRENT_LIST_DIR}/phase.hpp
    ${CMAKE_CURRENT_LIST_DIR}/phase.cpp
    ${CMAKE_CURRENT_LIST_DIR}/odometer.hpp
    ${CMAKE_CURRENT_LIST_DIR}/odometer.cpp
    ${CMAKE_CURRENT_LIST_DIR}/line_crossing.hpp
    ${CMAKE_CURRENT_LIST_DIR}/line_crossing.cpp
    ${CMAKE_CURRENT_LIST_DIR}/phase_inference.hpp
    ${CMAKE_CURRENT_LIST_DIR}/phase_inference.cpp
    ${CMAKE_CURRENT_LIST_DIR}/mission_map.hpp
    ${CMAKE_CURRENT_LIST_DIR}/mission_map.cpp
    ${CMAKE_CURRENT_LIST_DIR}/timeline.hpp
    ${CMAKE_CURRENT_LIST_DIR}/timeline.cpp
    ${CMAKE_CURRENT_LIST_DIR}/mission_tracker.hpp
    ${CMAKE_CURRENT_LIST_DIR}/mission_tracker.cpp
    ${CMAKE_CURRENT_LIST_DIR}/recording_follow.hpp
    ${CMAKE_CURRENT_LIST_DIR}/recording_follow.cpp
    ${CMAKE_CURRENT_LIST_DIR}/report.hpp
    ${CMAKE_CURRENT_LIST_DIR}/report.cpp)
