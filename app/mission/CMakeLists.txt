# ronny::mission: the mission as the station follows it (phase, reported or
# inferred; the judge's instants; the score by the competition rules; the
# event timeline; the mission report), in plain C++ without Qt, so that the
# station's model (app/model), `ronny report` (app/cli) and the simulator's
# judge (firmware/sim) count with the same code. See docs/mission.md.
ronny_app_library(mission
    phase.hpp phase.cpp
    score.hpp score.cpp
    odometer.hpp odometer.cpp
    line_crossing.hpp line_crossing.cpp
    phase_inference.hpp phase_inference.cpp
    mission_map.hpp mission_map.cpp
    timeline.hpp timeline.cpp
    mission_tracker.hpp mission_tracker.cpp)
target_link_libraries(ronny_mission PUBLIC ronny::recording ronny::protocol_cpp)
set_target_properties(ronny_mission PROPERTIES POSITION_INDEPENDENT_CODE ON)
