# ronny::runscore: scored test runs of the wall regulator (docs/tuning.md):
# the wall-following error the robot's regulator sees, computed from the
# recorded readings by the control unit's own regulator code
# (ronny::fw_control), over each straight stretch, with its RMS, peak and
# zero crossings per metre; and the traces of runs set side by side. No Qt,
# so that the station, its mission report and `ronny` score a run alike.
ronny_app_library(runscore
    regulator_gains.hpp regulator_gains.cpp
    wall_error.hpp wall_error.cpp
    straight_finder.hpp straight_finder.cpp
    error_statistics.hpp error_statistics.cpp
    run_scorer.hpp run_scorer.cpp
    run_start.hpp run_start.cpp
    run_trace.hpp run_trace.cpp
    overlay_csv.hpp overlay_csv.cpp
    score_text.hpp score_text.cpp)
target_link_libraries(ronny_runscore PUBLIC ronny::recording ronny::protocol_cpp ronny::fw_control)
