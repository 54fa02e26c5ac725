# ronny::bringup: a robot's first calibration from a person's measurements
# and the robot's telemetry (docs/bring-up.md#the-guided-bring-up): one
# step per file (which IR sensor is which, the encoder crossing, the start
# button, distance and rotation scales, the coast test, the IR sensors
# against a wall, the tape), the calibration files, and the paced write and
# read-back over the link. No Qt, so that the station's guided bring-up and
# `ronny calibration` share it. The fields' defaults and ranges are the
# firmware's own (ronny::fw_control, ronny::fw_sensor); a file is read as
# the simulator reads a maze (ronny::sim_maze's bounded text file).
ronny_app_library(bringup
    calibration_set.hpp calibration_set.cpp
    calibration_file.hpp calibration_file.cpp
    calibration_transfer.hpp calibration_transfer.cpp
    fixed_point.hpp
    step_outcome.hpp step_outcome.cpp
    telemetry_tally.hpp telemetry_tally.cpp
    ir_identification.hpp ir_identification.cpp
    encoder_crossing.hpp encoder_crossing.cpp
    start_button_check.hpp start_button_check.cpp
    distance_scale.hpp distance_scale.cpp
    rotation_scale.hpp rotation_scale.cpp
    stopping_distance.hpp stopping_distance.cpp
    brake_lead.hpp brake_lead.cpp
    ir_wall_fit.hpp ir_wall_fit.cpp
    tape_threshold.hpp tape_threshold.cpp)
target_link_libraries(ronny_bringup PUBLIC ronny::protocol_cpp
    PRIVATE ronny::fw_control ronny::fw_sensor ronny::sim_maze)
