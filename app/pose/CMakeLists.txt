# ronny::pose: where the robot is, as the station and `ronny export --track`
# work it out from what the robot sends (docs/pose-estimation.md), the path it
# took and the walls its IR sensors saw. No Qt, so that the `ronny` tool
# computes the very same track as the station without linking Qt: the robot's
# geometry and map frame come from the simulator's headers (ronny::sim_world).
ronny_app_library(pose
    pose.hpp pose.cpp
    map_area.hpp map_area.cpp
    speed_limits.hpp speed_limits.cpp
    pose_estimator.hpp pose_estimator.cpp
    pose_track.hpp pose_track.cpp
    ir_sightings.hpp ir_sightings.cpp
    seen_walls.hpp seen_walls.cpp)
target_link_libraries(ronny_pose PUBLIC ronny::protocol_cpp ronny::sim_world)
