# Tests of app/widgets: each panel on a model of its own, rendered offscreen.
ronny_station_tests(widgets SERIAL
  PARALLEL_SUITES AboutDialog EventTimeline LabelCache MapPanel MapPathLayer LightAndDark/Palettes
    ProtocolInspector SeekBar SensorPlot SessionDelete SessionListBadFiles SessionListColumns
    SessionListResult SessionListSelection SessionNotes SessionResultOfMission
    SessionResultOfSwitchedMission TuningInput TuningPanel
  SOURCES
    map_view_test.cpp
    map_path_layer_test.cpp
    sensor_panel_test.cpp
    sensor_plot_test.cpp
    label_cache_test.cpp
    event_timeline_view_test.cpp
    protocol_inspector_test.cpp
    tuning_input_test.cpp
    tuning_panel_test.cpp
    about_dialog_test.cpp
    palette_test.cpp
    session_list_test.cpp
    session_selection_test.cpp
    session_delete_test.cpp
    session_note_test.cpp
    session_result_test.cpp
    session_list_steps.hpp session_list_steps.cpp
    replay_seek_bar_test.cpp
  LIBRARIES ronny::widgets ronny::version ronny::sim)
target_compile_definitions(widgets_tests PRIVATE RONNY_MAZE_DIR="${PROJECT_SOURCE_DIR}/resources/mazes")
# The palette test writes its renders (palette-light-*.png, palette-dark-*.png)
# into the output folder.
ronny_test_output_folder(widgets_tests)
