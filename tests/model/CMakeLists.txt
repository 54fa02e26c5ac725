# Tests of app/model: the models alone, fed decoded events.
ronny_station_tests(model
  SOURCES
    map_window_test.cpp
    map_model_test.cpp
    station_models_test.cpp
    ir_sensors_test.cpp
    link_stats_test.cpp
    link_health_test.cpp
    mission_model_test.cpp
    plausibility_check_test.cpp
    regulator_tuning_test.cpp
    sensor_history_test.cpp
    series_extremes_test.cpp
    ir_mapping_test.cpp
  LIBRARIES ronny::model ronny_pose_truth)
ronny_test_output_folder(model_tests)
