# ronny::mission: the mission as the station follows it (phase, reported or
# inferred; the judge's instants; the event timeline; the mission report),
# in plain C++ without Qt, so that the station's model (app/model) and
# `ronny report` (app/cli) follow a mission with the same code. See
# docs/mission.md.
#
# ronny::mission_score: the competition's score alone (score.hpp), needing
# nothing: the simulator's judge (firmware/sim) counts with it too, without
# taking the rest.
include(${CMAKE_CURRENT_SOURCE_DIR}/sources.cmake)
add_library(ronny_mission_score STATIC ${RONNY_MISSION_SCORE_SOURCES})
add_library(ronny::mission_score ALIAS ronny_mission_score)
target_include_directories(ronny_mission_score PUBLIC ${PROJECT_SOURCE_DIR}/app)
ronny_warnings(ronny_mission_score)

ronny_app_library(mission ${RONNY_MISSION_SOURCES})
target_link_libraries(ronny_mission PUBLIC ronny::mission_score ronny::recording ronny::runscore ronny::protocol_cpp)
set_target_properties(ronny_mission ronny_mission_score PROPERTIES POSITION_INDEPENDENT_CODE ON)
