# ronny::model: what the ground station knows about the robot and the link
# (map, robot state, traffic, sensor history, protocol log) and the one place
# decoded events change it. QtCore only: no widgets, no colours.
set(CMAKE_AUTOMOC ON)
ronny_app_library(model
    dialect_check.hpp dialect_check.cpp
    ir_sensors.hpp ir_sensors.cpp
    link_health.hpp link_health.cpp
    link_stats.hpp link_stats.cpp
    mission_model.hpp mission_model.cpp
    map_window.hpp map_window.cpp
    map_model.hpp map_model.cpp
    plausibility_check.hpp plausibility_check.cpp
    regulator_tuning.hpp regulator_tuning.cpp
    robot_state.hpp robot_state.cpp
    sensor_history.hpp sensor_history.cpp
    series_extremes.hpp series_extremes.cpp
    protocol_log.hpp protocol_log.cpp
    test_run_score.hpp test_run_score.cpp
    station_models.hpp station_models.cpp)
target_link_libraries(ronny_model PUBLIC ronny::mission ronny::recording ronny::protocol_cpp ronny::pose ronny::runscore
                                         Qt6::Core)
